#include "models/cli/measured_input.h"

#include <algorithm>

#include <fmt/format.h>

#include "models/analysis/measurement_envelope.h"

namespace edrive::cli {

analysis::MeasuredMap read_measured_for(const std::string& path, const gearbox::GearboxSpec& spec, bool allow_outside_rating,
                                        WarningLog& log) {
  analysis::MeasuredMap m = analysis::read_measured_map(path);
  const auto findings = analysis::envelope_findings(m, spec, allow_outside_rating);
  // One occasion per row, so the report reads "at 2 of 40 measured rows, first at line 3".
  const bool was_listening = log.listening();
  log.listen(true);
  for (const auto& p : m.points) {
    for (const auto& f : findings)
      if (std::find(f.lines.begin(), f.lines.end(), p.line) != f.lines.end()) log.report(m.source, f.message);
    log.count_occasion(Occasion::MeasuredRow, fmt::format("line {}", p.line));
  }
  log.listen(was_listening);
  return m;
}

}  // namespace edrive::cli
