// gear_pair_spec: the gear pair of a stage as GearPair (the builder) and the mesh check (the reader) receive it.
#include <gtest/gtest.h>

#include "models/gearbox/gear_pair_spec.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/models/edited_data_file.h"

namespace edrive {
namespace {

// The stage-1 pair of the shipped file (erad2450.json "gears", "stages").
TEST(GearPairSpec, FromTheStageAndItsGears) {
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(test::shipped_erad2450());
  const gear::HelicalGearPairSpec s = gearbox::gear_pair_spec(spec, spec.stages[0]);
  EXPECT_EQ(s.z1, 27);
  EXPECT_EQ(s.z2, 79);
  EXPECT_EQ(s.m_n_mm, 1.86);
  EXPECT_EQ(s.alpha_n_deg, 18.0);
  EXPECT_EQ(s.beta_deg, 18.0);
  EXPECT_EQ(s.b1_mm, 42.0);
  EXPECT_EQ(s.b2_mm, 39.0);
  EXPECT_EQ(s.d_a1_mm, 58.411);
  EXPECT_EQ(s.d_a2_mm, 158.08);
  EXPECT_EQ(s.a_mm, 104.0);
  EXPECT_EQ(s.pinion_hand, gear::GearHand::Right);
  EXPECT_EQ(gearbox::gear_pair_spec(spec, spec.stages[1]).pinion_hand, gear::GearHand::Left);  // s2_pinion is left-handed
}

}  // namespace
}  // namespace edrive
