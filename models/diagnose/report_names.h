// Names the JSON and the text report share: an effect's id by index ("-" for none) and a mode's name.
#pragma once

#include <string>

#include "models/diagnose/effect_selection.h"

namespace edrive::diagnose {

inline std::string id_of(const Report& r, int j) {
  return j >= 0 && j < static_cast<int>(r.effects.size()) ? r.effects[static_cast<std::size_t>(j)].id : "-";
}

inline std::string mode_name(int m) { return m == 0 ? "motor" : "generator"; }

}  // namespace edrive::diagnose
