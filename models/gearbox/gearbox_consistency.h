// Physical consistency of a gearbox data file beyond the range of each field: the geometry must be buildable
// (tip above root and base circle, the mesh clears the roots, the centre distance allows an involute mesh), parts
// on one shaft must not overlap axially, the oil fill is one, the dipping depth is within the wheel.
#pragma once

#include "models/gearbox/gearbox_spec.h"

namespace edrive::gearbox {

// Throws InputError "<file>: <JSON path>: <quantity> <value> <relation> <limit>", e.g.
// "erad2450.json: /churning/depth_mm: immersion depth 500 mm exceeds the tip radius d_a/2 = 113.613 mm of gear 's2_wheel'".
void check_consistency(const GearboxSpec& g);

}  // namespace edrive::gearbox
