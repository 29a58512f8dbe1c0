// StepQuadrature (solver/step_quadrature.h): adaptive Simpson over an integrator's steps, checked against
// integrals done by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/error.h"
#include "solver/step_quadrature.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// Integrates f over [a, b] in `steps` equal steps, the rates at the step ends shared as a session would.
double integrate(StepQuadrature& q, double a, double b, int steps, const std::function<double(double)>& f) {
  double sum = 0.0;
  const StepQuadrature::Rates rates = [&](double t, double* out) { out[0] = f(t); };
  double f_a = f(a);
  for (int k = 0; k < steps; ++k) {
    const double t0 = a + (b - a) * k / steps, t1 = a + (b - a) * (k + 1) / steps;
    const double f_b = f(t1);
    q.integrate(t0, t1, &f_a, &f_b, rates, &sum);
    f_a = f_b;
  }
  return sum;
}

// The error test is on Simpson's rule (order 4), the result Boole's (exact up to degree 5): integral_0^2 t^5 dt
// = 2^6 / 6 = 10.6667 comes out exact to rounding at a loose tolerance. Simpson's error on [0, 2] is
// (b - a)^5 / 2880 * 120 = 1.33, on the halves 1/16 of that: |difference| = 1.25 <= 15 * 0.1 * 10.67 passes.
TEST(StepQuadrature, QuinticIsExactAtALooseTolerance) {
  StepQuadrature q(1, 0.1, {0.0});
  EXPECT_NEAR(integrate(q, 0.0, 2.0, 1, [](double t) { return std::pow(t, 5); }), 64.0 / 6.0, 1e-12);
  EXPECT_EQ(q.evaluations(), 3);
  EXPECT_EQ(q.refinements(), 0);
}

// integral_0^pi sin t dt = 2, one step, refined until the tolerance holds.
TEST(StepQuadrature, SineOverOneStepMeetsItsTolerance) {
  StepQuadrature q(1, 1e-10, {1e-12});
  EXPECT_NEAR(integrate(q, 0.0, std::numbers::pi, 1, [](double t) { return std::sin(t); }), 2.0, 1e-9);
  EXPECT_GT(q.refinements(), 0);
  EXPECT_EQ(q.unconverged(), 0);
}

// Over many steps the sums accumulate: integral_0^1 e^t dt = e - 1 = 1.718281828. On a step of h = 0.1 Simpson's
// error is about h^5 / 2880 e^t <= 9.4e-9, within 15 * 0.1 * 1e-8 * 1.7 = 2.6e-8: every step passes at once.
TEST(StepQuadrature, SumsAccumulateOverSteps) {
  StepQuadrature q(1, 1e-8, {0.0});
  EXPECT_NEAR(integrate(q, 0.0, 1.0, 10, [](double t) { return std::exp(t); }), std::numbers::e - 1.0, 1e-11);
  EXPECT_EQ(q.evaluations(), 30);  // 3 per step
}

// A kink inside a step: integral_0^1 |t - 0.3| dt = 0.3^2/2 + 0.7^2/2 = 0.29; halving closes in on it. The piece
// holding the kink has an error ~ h^2 against a tolerance ~ h, so that one piece stops at the depth limit
// (h = 2^-12) and is counted; its error, ~1e-9 here, is what is left.
TEST(StepQuadrature, KinkIsRefinedAround) {
  StepQuadrature q(1, 1e-8, {0.0});
  EXPECT_NEAR(integrate(q, 0.0, 1.0, 1, [](double t) { return std::abs(t - 0.3); }), 0.29, 3e-9);
  EXPECT_GT(q.refinements(), 3);
  EXPECT_EQ(q.unconverged(), 1);
}

// Two meters with their own tolerances: a loose one does not stop the tight one's refinement.
// integral_0^2 (1 + t^6) dt = 2 + 2^7 / 7 = 20.2857; integral_0^2 cos(3 t) dt = sin(6) / 3 = -0.0931385.
TEST(StepQuadrature, EachMeterHasItsOwnTolerance) {
  StepQuadrature q(2, 1e-11, {1.0, 1e-13});
  double sums[2] = {0.0, 0.0};
  const StepQuadrature::Rates rates = [](double t, double* out) {
    out[0] = 1.0 + std::pow(t, 6);
    out[1] = std::cos(3.0 * t);
  };
  const double fa[2] = {1.0, 1.0}, fb[2] = {65.0, std::cos(6.0)};
  q.integrate(0.0, 2.0, fa, fb, rates, sums);
  EXPECT_NEAR(sums[0], 2.0 + 128.0 / 7.0, 1e-9);
  EXPECT_NEAR(sums[1], std::sin(6.0) / 3.0, 1e-11);
}

TEST(StepQuadrature, WrongToleranceCountIsAModelError) {
  test::expect_error<ModelError>([] { StepQuadrature q(2, 1e-6, {1e-8}); }, {"1 absolute tolerances for 2 meters"});
}

}  // namespace
}  // namespace edrive
