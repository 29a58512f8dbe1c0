#include "models/cli/warning_report.h"

#include <iostream>

namespace edrive::cli {

void print_warnings(const WarningLog& log, std::ostream& report) {
  report.flush();
  for (const auto& line : warning_lines(log)) std::cerr << line << "\n";
}

nlohmann::json warnings_json(const WarningLog& log) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : log.entries())
    a.push_back({{"source", e.source}, {"message", e.message}, {"count", e.count}, {"of", log.occasions(e.occasion)},
                 {"occasion", to_string(e.occasion)}, {"first", e.first}});
  return a;
}

}  // namespace edrive::cli
