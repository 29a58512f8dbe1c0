#include "models/cli/measured_input.h"

#include "models/analysis/measurement_envelope.h"

namespace edrive::cli {

analysis::MeasuredMap read_measured_for(const std::string& path, const gearbox::GearboxSpec& spec, bool allow_outside_rating,
                                        std::ostream& os) {
  analysis::MeasuredMap m = analysis::read_measured_map(path);
  // Printed here, locally: the warnings are per file and read once per command.
  for (const auto& w : analysis::check_envelope(m, spec, allow_outside_rating)) os << "warning: " << w << "\n";
  return m;
}

}  // namespace edrive::cli
