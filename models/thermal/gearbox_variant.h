// Which gearbox model a run uses: the physical gearbox (every loss at the temperature of its part) or the
// map-based one (the 3-D loss table of models/thermal/loss_table.h). The command line's word is parsed into it
// once, where the option is read; the models switch on the enum.
#pragma once

#include <string>

namespace edrive::thermal {

enum class GearboxVariant { Physical, Map };

// "physical" | "map"; any other word is an InputError "<option>: '<word>' is not one of physical, map".
GearboxVariant parse_gearbox_variant(const std::string& word, const std::string& option);

// The word for a variant, as the command line spells it (reports, JSON).
std::string to_string(GearboxVariant variant);

}  // namespace edrive::thermal
