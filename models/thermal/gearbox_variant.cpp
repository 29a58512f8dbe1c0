#include "models/thermal/gearbox_variant.h"

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::thermal {

GearboxVariant parse_gearbox_variant(const std::string& word, const std::string& option) {
  if (word == "physical") return GearboxVariant::Physical;
  if (word == "map") return GearboxVariant::Map;
  throw InputError(fmt::format("{}: '{}' is not one of physical, map", option, word));
}

std::string to_string(GearboxVariant variant) { return variant == GearboxVariant::Map ? "map" : "physical"; }

}  // namespace edrive::thermal
