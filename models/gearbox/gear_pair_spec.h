// The published data of a stage's gear pair (catalogue units), from the gears a data file describes: what the
// builder gives GearPair and what the reader's mesh check (gearbox_consistency.cpp) gives the geometry.
#pragma once

#include "components/losses/helical_gear_geometry.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::gearbox {

// Pinion (index 1) and wheel (index 2) of `stage`; the pair shares the pinion's module, angles and hand.
gear::HelicalGearPairSpec gear_pair_spec(const GearboxSpec& spec, const StageSpec& stage);

}  // namespace edrive::gearbox
