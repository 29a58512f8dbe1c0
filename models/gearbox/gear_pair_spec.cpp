#include "models/gearbox/gear_pair_spec.h"

namespace edrive::gearbox {

gear::HelicalGearPairSpec gear_pair_spec(const GearboxSpec& spec, const StageSpec& stage) {
  const GearSpec& p = spec.gear(stage.pinion);
  const GearSpec& w = spec.gear(stage.wheel);
  return {.z1 = p.z, .z2 = w.z, .m_n_mm = p.m_n_mm, .alpha_n_deg = p.alpha_n_deg, .beta_deg = p.beta_deg,
          .b1_mm = p.b_mm, .b2_mm = w.b_mm, .d_a1_mm = p.d_a_mm, .d_a2_mm = w.d_a_mm,
          .a_mm = stage.centre_distance_mm, .pinion_hand = p.hand};
}

}  // namespace edrive::gearbox
