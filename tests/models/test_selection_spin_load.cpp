// The spin/load split of the first stage (diagnosis.md step 1): a residual made exactly of c1 w + c2 w^2 + k |P|
// is recovered, and the part that carries it dominates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/diagnose/spin_load_split.h"

namespace edrive::diagnose {
namespace {

// Six points, sigma 2 W; z from the residual c1 w + c2 w^2 + k |P_out| (w in rad/s).
struct Problem {
  std::vector<Observation> obs;
  Eigen::VectorXd sigma, z;
};

Problem residual_of(double c1, double c2, double k) {
  const double speeds[] = {100, 200, 300, 400, 500, 600}, torques[] = {50, 400, 100, 800, 200, 60};
  Problem p;
  p.sigma = Eigen::VectorXd::Constant(6, 2.0);
  p.z.resize(6);
  for (int i = 0; i < 6; ++i) {
    Observation o;
    o.output_speed_rpm = speeds[i];
    o.output_torque_Nm = torques[i];
    const double w = speeds[i] * std::numbers::pi / 30.0;
    o.output_power_W = -torques[i] * w;  // the sign is ignored
    p.obs.push_back(o);
    p.z(i) = (c1 * w + c2 * w * w + k * std::abs(o.output_power_W)) / 2.0;
  }
  return p;
}

TEST(SelectionSpinLoad, RecoversAnExactResidual) {
  const Problem p = residual_of(1.5, 0.02, 0.01);
  const SpinLoadSplit s = spin_load_split(p.obs, p.sigma, p.z);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.c1_W_s, 1.5, 1e-8);
  EXPECT_NEAR(s.c2_W_s2, 0.02, 1e-10);
  EXPECT_NEAR(s.k, 0.01, 1e-12);
  EXPECT_GT(s.spin_delta_chi2, 9.21);
  EXPECT_GT(s.load_delta_chi2, 6.63);
}

TEST(SelectionSpinLoad, ThePartThatCarriesTheResidualDominates) {
  const Problem load = residual_of(0.0, 0.0, 0.01);
  const SpinLoadSplit l = spin_load_split(load.obs, load.sigma, load.z);
  EXPECT_NEAR(l.spin_delta_chi2, 0.0, 1e-9);  // the load term alone fits exactly
  EXPECT_EQ(l.dominant, "load");
  const Problem spin = residual_of(2.0, 0.0, 0.0);
  EXPECT_EQ(spin_load_split(spin.obs, spin.sigma, spin.z).dominant, "spin");
  const Problem none = residual_of(0.0, 0.0, 0.0);
  const SpinLoadSplit n = spin_load_split(none.obs, none.sigma, none.z);
  EXPECT_TRUE(n.valid);
  EXPECT_EQ(n.dominant, "neither");
  // Three points leave no degree of freedom for the three terms.
  std::vector<Observation> three(load.obs.begin(), load.obs.begin() + 3);
  EXPECT_FALSE(spin_load_split(three, load.sigma.head(3), load.z.head(3)).valid);
}

}  // namespace
}  // namespace edrive::diagnose
