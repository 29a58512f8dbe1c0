#include "models/gearbox/gearbox_spec.h"

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::gearbox {

const GearSpec& GearboxSpec::gear(const std::string& id) const {
  for (const auto& g : gears)
    if (g.id == id) return g;
  throw InputError(fmt::format("{}: no gear '{}'", source, id));
}

double GearboxSpec::overall_ratio() const {
  // Follow the stages from the input shaft to the output shaft (couplings have ratio 1).
  std::map<std::string, std::string> coupled;
  auto canonical = [&](std::string s) {
    for (int k = 0; k < 16; ++k) {
      bool changed = false;
      for (const auto& c : couplings) {
        if (c.b == s) { s = c.a; changed = true; }
      }
      if (!changed) break;
    }
    return s;
  };
  std::string at = canonical(input_shaft);
  double ratio = 1.0;
  for (std::size_t guard = 0; guard <= stages.size(); ++guard) {
    if (at == canonical(output_shaft)) return ratio;
    bool moved = false;
    for (const auto& st : stages) {
      const auto& p = gear(st.pinion);
      const auto& w = gear(st.wheel);
      if (canonical(p.shaft) == at) {
        ratio *= static_cast<double>(w.z) / p.z;
        at = canonical(w.shaft);
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  throw InputError(fmt::format("{}: no chain of stages leads from the input shaft '{}' to the output shaft '{}'", source,
                               input_shaft, output_shaft));
}

}  // namespace edrive::gearbox
