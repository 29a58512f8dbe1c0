// Unit tests for the smooth limits of lib/scalar_math.h (smooth_floor, smooth_cap, softplus, scaled_softplus,
// softplus_floor, softplus_cap): hand values, the stated error bounds, and exact AD derivatives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/dual.h"
#include "lib/scalar_math.h"

namespace edrive {
namespace {

constexpr double kTol = 1e-15;
constexpr double kLn2 = 0.6931471805599453;

using D1 = Dual<1>;

TEST(SmoothFloor, PowerMeanHandValues) {
  // (0^8 + 0.5^8)^(1/8) = 0.5: the floor holds.
  EXPECT_NEAR(smath::smooth_floor(0.0, 0.5), 0.5, kTol);
  // At x = lo: 2^(1/8) lo.
  EXPECT_NEAR(smath::smooth_floor(1.0, 1.0), 1.0905077326652577, kTol);
  // (3^8 + 4^8)^(1/8) = 72097^(1/8) = 4.04799203437848.
  EXPECT_NEAR(smath::smooth_floor(3.0, 4.0), 4.04799203437848, 4 * kTol);
}

TEST(SmoothFloor, ErrorBoundAboveTheFloor) {
  // Relative excess over x below (lo/x)^8 / 8, and below 1e-6 once x > 4.4 lo.
  for (double x : {1.5, 2.0, 4.4, 10.0}) {
    const double rel = smath::smooth_floor(x, 1.0) / x - 1.0;
    EXPECT_GT(rel, 0.0) << x;
    EXPECT_LT(rel, std::pow(1.0 / x, 8.0) / 8.0) << x;
  }
  EXPECT_LT(smath::smooth_floor(4.4, 1.0) / 4.4 - 1.0, 1e-6);
}

TEST(SmoothFloor, DerivativeAtTheFloor) {
  // d/dx (x^8 + lo^8)^(1/8) = x^7 (x^8 + lo^8)^(-7/8) = 2^(-7/8) at x = lo = 1.
  const D1 f = smath::smooth_floor(D1::seeded(1.0, 0), D1(1.0));
  EXPECT_NEAR(f.d[0], 0.5452538663326288, kTol);
}

TEST(SmoothCap, PowerMeanHandValues) {
  EXPECT_NEAR(smath::smooth_cap(0.0, 0.2), 0.0, kTol);
  // At x = hi: 2^(-1/8) hi.
  EXPECT_NEAR(smath::smooth_cap(1.0, 1.0), 0.9170040432046712, kTol);
  // Far above the cap: 0.5 (1 + 2.5^8)^(-1/8) = 0.19998362203699543, within (hi/x)^8/8 of hi.
  EXPECT_NEAR(smath::smooth_cap(0.5, 0.2), 0.19998362203699543, kTol);
  // Below the cap the relative shortfall is below (x/hi)^8 / 8 (1e-6 once x < 0.23 hi).
  for (double x : {0.1, 0.23, 0.5, 0.8}) {
    const double rel = 1.0 - smath::smooth_cap(x, 1.0) / x;
    EXPECT_GT(rel, 0.0) << x;
    EXPECT_LT(rel, std::pow(x, 8.0) / 8.0) << x;
  }
  EXPECT_LT(1.0 - smath::smooth_cap(0.23, 1.0) / 0.23, 1e-6);
}

TEST(Softplus, HandValuesAndNoOverflow) {
  EXPECT_NEAR(smath::softplus(0.0), kLn2, kTol);
  EXPECT_NEAR(smath::softplus(1.0), 1.3132616875182228, 2 * kTol);   // ln(1 + e)
  EXPECT_NEAR(smath::softplus(-1.0), 0.31326168751822286, kTol);     // ln(1 + 1/e) = softplus(1) - 1
  // Both branches avoid overflowing exp: exactly z and 0 far out.
  EXPECT_EQ(smath::softplus(800.0), 800.0);
  EXPECT_EQ(smath::softplus(-800.0), 0.0);
  // Above max(z, 0) by less than exp(-|z|).
  for (double z : {-5.0, -0.5, 0.5, 5.0}) {
    const double excess = smath::softplus(z) - std::max(z, 0.0);
    EXPECT_GT(excess, 0.0) << z;
    EXPECT_LT(excess, std::exp(-std::abs(z))) << z;
  }
}

TEST(Softplus, DerivativeIsTheLogistic) {
  // d/dz log(1 + e^z) = 1 / (1 + e^-z): 0.5 at 0, 1 / (1 + e^-1) = 0.7310585786300049 at 1 (either branch).
  EXPECT_NEAR(smath::softplus(D1::seeded(0.0, 0)).d[0], 0.5, kTol);
  EXPECT_NEAR(smath::softplus(D1::seeded(1.0, 0)).d[0], 0.7310585786300049, kTol);
  EXPECT_NEAR(smath::softplus(D1::seeded(-1.0, 0)).d[0], 1.0 - 0.7310585786300049, kTol);
}

TEST(ScaledSoftplus, HandValues) {
  // w log(1 + exp(x/w)): w ln 2 at x = 0, w ln(1 + e) at x = w, x + w ln(1 + 1/e) = x + (w ln(1 + e) - w) too.
  EXPECT_NEAR(smath::scaled_softplus(0.0, 1e-4), 1e-4 * kLn2, 1e-20);
  EXPECT_NEAR(smath::scaled_softplus(1e-4, 1e-4), 1e-4 * 1.3132616875182228, 1e-19);
  EXPECT_NEAR(smath::scaled_softplus(-1e-4, 1e-4), 1e-4 * 0.31326168751822286, 1e-19);
  EXPECT_EQ(smath::scaled_softplus(0.2, 1e-4), 0.2);  // exp(-2000) = 0
  // The same function as softplus_floor(x, 0, w), rounded differently: equal to rounding.
  for (double x : {-3.0, -0.3, 0.0, 0.7, 2.0})
    EXPECT_NEAR(smath::scaled_softplus(x, 1.5), smath::softplus_floor(x, 0.0, 1.5), 1e-15) << x;
}

TEST(SoftplusFloor, HandValuesAndBound) {
  // lo + w ln 2 at x = lo (h_min = 1 mm as the churning components use it).
  EXPECT_NEAR(smath::softplus_floor(1e-3, 1e-3, 1e-3), 1e-3 * (1.0 + kLn2), 1e-18);
  // 40 widths above the floor it is x to double precision (excess w e^-40 = 4e-21).
  EXPECT_NEAR(smath::softplus_floor(41e-3, 1e-3, 1e-3), 41e-3, 1e-18);
  // Far below: lo (excess w e^-40).
  EXPECT_NEAR(smath::softplus_floor(-39e-3, 1e-3, 1e-3), 1e-3, 1e-18);
  for (double x : {-2.0, 0.0, 0.5, 1.0, 1.5, 4.0}) {
    const double excess = smath::softplus_floor(x, 1.0, 0.5) - std::max(x, 1.0);
    EXPECT_GT(excess, 0.0) << x;
    EXPECT_LT(excess, 0.5 * std::exp(-std::abs(x - 1.0) / 0.5) + 4e-15) << x;  // + rounding of the sum
  }
  // Mixed scalar types as in the residuals (dual x, double limit and width): slope 1/2 at x = lo.
  const D1 f = smath::softplus_floor(D1::seeded(313.15, 0), 313.15, 1.0);
  EXPECT_NEAR(f.v, 313.15 + kLn2, 1e-13);
  EXPECT_NEAR(f.d[0], 0.5, kTol);
}

TEST(SoftplusCap, HandValuesAndBound) {
  EXPECT_NEAR(smath::softplus_cap(2.0, 2.0, 0.1), 2.0 - 0.1 * kLn2, kTol);
  EXPECT_NEAR(smath::softplus_cap(-2.0, 2.0, 0.1), -2.0, kTol);  // 40 widths below: x
  EXPECT_NEAR(smath::softplus_cap(6.0, 2.0, 0.1), 2.0, kTol);    // 40 widths above: hi
  for (double x : {0.0, 1.9, 2.0, 2.1, 3.0}) {
    const double shortfall = std::min(x, 2.0) - smath::softplus_cap(x, 2.0, 0.1);
    EXPECT_GT(shortfall, 0.0) << x;
    EXPECT_LT(shortfall, 0.1 * std::exp(-std::abs(x - 2.0) / 0.1) + 4e-15) << x;  // + rounding of the sum
  }
}

}  // namespace
}  // namespace edrive
