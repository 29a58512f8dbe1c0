// Unit tests for lib/dual.h (forward-mode dual numbers) and lib/scalar_math.h (math usable on double
// and Dual). Every expected derivative is the analytic formula evaluated by hand at the stated point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "lib/dual.h"
#include "lib/scalar_math.h"

namespace edrive {
namespace {

constexpr double kTol = 1e-14;
constexpr double kPi = 3.14159265358979323846;

using D1 = Dual<1>;
using D2 = Dual<2>;
using D3 = Dual<3>;

// ---------------------------------------------------------------------------------------------
// Construction, seeding, value_of
// ---------------------------------------------------------------------------------------------

TEST(DualBasics, ConstructionAndSeeding) {
  const D2 zero;
  EXPECT_EQ(zero.v, 0.0);
  EXPECT_EQ(zero.d[0], 0.0);
  EXPECT_EQ(zero.d[1], 0.0);
  const D2 c = 5.0;  // implicit from a constant: no derivative
  EXPECT_EQ(c.v, 5.0);
  EXPECT_EQ(c.d[0], 0.0);
  EXPECT_EQ(c.d[1], 0.0);
  const D2 x = D2::seeded(2.0, 1);
  EXPECT_EQ(x.v, 2.0);
  EXPECT_EQ(x.d[0], 0.0);
  EXPECT_EQ(x.d[1], 1.0);
  const D2 y = D2::seeded(-1.5, 0, 3.0);
  EXPECT_EQ(y.v, -1.5);
  EXPECT_EQ(y.d[0], 3.0);
  EXPECT_EQ(y.d[1], 0.0);
}

TEST(DualBasics, ValueOf) {
  EXPECT_EQ(value_of(2.5), 2.5);
  EXPECT_EQ(value_of(D3::seeded(-4.25, 2)), -4.25);
  EXPECT_EQ(value_of(sin(D1::seeded(0.0, 0))), 0.0);  // sin(0) = 0
}

TEST(DualBasics, TheFrameworksDualsHaveFourAndEightDirections) {
  static_assert(std::is_same_v<SmallDual, Dual<4>> && SmallDual::directions == 4);
  static_assert(std::is_same_v<LargeDual, Dual<8>> && LargeDual::directions == 8);
  const LargeDual x = LargeDual::seeded(1.0, 7);
  EXPECT_EQ(x.d.size(), 8u);
  EXPECT_EQ(x.d[7], 1.0);
}

TEST(DualBasics, ComparisonsUseTheValueOnly) {
  const D1 a = D1::seeded(1.0, 0, 100.0), b(2.0);
  EXPECT_TRUE(a < b);
  EXPECT_TRUE(a <= b);
  EXPECT_FALSE(a > b);
  EXPECT_TRUE(b >= a);
  EXPECT_TRUE(a == 1.0);  // derivative 100 is ignored
  EXPECT_TRUE(1.0 == a);
  EXPECT_TRUE(a != b);
  EXPECT_TRUE(0.5 < a);
  EXPECT_TRUE(a > 0.5);
}

TEST(DualBasics, IsFinite) {
  EXPECT_TRUE(isfinite(D1::seeded(1.0, 0)));
  EXPECT_FALSE(isfinite(D1(std::numeric_limits<double>::infinity())));
  // sqrt at 0: value 0, derivative 0.5/0 = inf -> not finite.
  EXPECT_FALSE(isfinite(sqrt(D1::seeded(0.0, 0))));
}

// ---------------------------------------------------------------------------------------------
// Arithmetic
// ---------------------------------------------------------------------------------------------

TEST(DualArithmetic, SumDifferenceProduct) {
  const D2 x = D2::seeded(2.0, 0), y = D2::seeded(5.0, 1);
  const D2 s = x + y;  // 7, grad (1, 1)
  EXPECT_EQ(s.v, 7.0);
  EXPECT_EQ(s.d[0], 1.0);
  EXPECT_EQ(s.d[1], 1.0);
  const D2 m = x - y;  // -3, grad (1, -1)
  EXPECT_EQ(m.v, -3.0);
  EXPECT_EQ(m.d[0], 1.0);
  EXPECT_EQ(m.d[1], -1.0);
  const D2 p = x * y;  // 10, grad (y, x) = (5, 2)
  EXPECT_EQ(p.v, 10.0);
  EXPECT_EQ(p.d[0], 5.0);
  EXPECT_EQ(p.d[1], 2.0);
  const D2 n = -x;  // -2, grad (-1, 0)
  EXPECT_EQ(n.v, -2.0);
  EXPECT_EQ(n.d[0], -1.0);
  EXPECT_EQ(n.d[1], 0.0);
  const D2 u = +x;
  EXPECT_EQ(u.v, 2.0);
  EXPECT_EQ(u.d[0], 1.0);
}

TEST(DualArithmetic, MixedWithDoubles) {
  const D1 x = D1::seeded(2.0, 0);
  const D1 a = x + 3.0, b = 3.0 + x, c = x - 3.0, d = 3.0 - x, e = x * 3.0, f = 3.0 * x, g = x / 4.0;
  EXPECT_EQ(a.v, 5.0);   // d/dx (x + 3) = 1
  EXPECT_EQ(a.d[0], 1.0);
  EXPECT_EQ(b.v, 5.0);
  EXPECT_EQ(b.d[0], 1.0);
  EXPECT_EQ(c.v, -1.0);  // d/dx (x - 3) = 1
  EXPECT_EQ(c.d[0], 1.0);
  EXPECT_EQ(d.v, 1.0);   // d/dx (3 - x) = -1
  EXPECT_EQ(d.d[0], -1.0);
  EXPECT_EQ(e.v, 6.0);   // d/dx 3x = 3
  EXPECT_EQ(e.d[0], 3.0);
  EXPECT_EQ(f.v, 6.0);
  EXPECT_EQ(f.d[0], 3.0);
  EXPECT_EQ(g.v, 0.5);   // d/dx x/4 = 0.25
  EXPECT_EQ(g.d[0], 0.25);
}

TEST(DualArithmetic, Division) {
  const D2 a = D2::seeded(3.0, 0), b = D2::seeded(4.0, 1);
  const D2 q = a / b;  // 3/4 = 0.75; d/da = 1/b = 0.25; d/db = -a/b^2 = -3/16 = -0.1875
  EXPECT_NEAR(q.v, 0.75, kTol);
  EXPECT_NEAR(q.d[0], 0.25, kTol);
  EXPECT_NEAR(q.d[1], -0.1875, kTol);
  const D1 x = D1::seeded(2.0, 0);
  const D1 r = 1.0 / x;  // 0.5; d/dx 1/x = -1/x^2 = -0.25
  EXPECT_NEAR(r.v, 0.5, kTol);
  EXPECT_NEAR(r.d[0], -0.25, kTol);
  const D1 s = 6.0 / x;  // 3; -6/x^2 = -1.5
  EXPECT_NEAR(s.v, 3.0, kTol);
  EXPECT_NEAR(s.d[0], -1.5, kTol);
}

TEST(DualArithmetic, CompoundAssignmentWithSelf) {
  D1 x = D1::seeded(2.0, 0);
  x *= x;  // x^2 = 4, derivative 2x = 4
  EXPECT_EQ(x.v, 4.0);
  EXPECT_EQ(x.d[0], 4.0);
  // Aliased operands (through a reference, so compilers do not flag a self-assignment): the operators
  // must read the right-hand side before overwriting the left-hand side.
  D1 y = D1::seeded(3.0, 0);
  const D1& y_alias = y;
  y /= y_alias;  // y/y = 1, derivative (1*3 - 3*1)/9 = 0
  EXPECT_EQ(y.v, 1.0);
  EXPECT_EQ(y.d[0], 0.0);
  D1 z = D1::seeded(3.0, 0);
  z += z;  // 2z = 6, derivative 2
  EXPECT_EQ(z.v, 6.0);
  EXPECT_EQ(z.d[0], 2.0);
  const D1& z_alias = z;
  z -= z_alias;  // 0, derivative 0
  EXPECT_EQ(z.v, 0.0);
  EXPECT_EQ(z.d[0], 0.0);
}

// ---------------------------------------------------------------------------------------------
// Elementary functions
// ---------------------------------------------------------------------------------------------

TEST(DualFunctions, SinCosTan) {
  const D1 s = sin(D1::seeded(kPi / 6.0, 0));  // sin(pi/6) = 0.5, cos(pi/6) = sqrt(3)/2
  EXPECT_NEAR(s.v, 0.5, kTol);
  EXPECT_NEAR(s.d[0], 0.8660254037844386, kTol);
  const D1 c = cos(D1::seeded(kPi / 3.0, 0));  // cos(pi/3) = 0.5, -sin(pi/3) = -sqrt(3)/2
  EXPECT_NEAR(c.v, 0.5, kTol);
  EXPECT_NEAR(c.d[0], -0.8660254037844386, kTol);
  const D1 t = tan(D1::seeded(kPi / 4.0, 0));  // tan(pi/4) = 1, 1 + tan^2 = 2
  EXPECT_NEAR(t.v, 1.0, kTol);
  EXPECT_NEAR(t.d[0], 2.0, 1e-13);
}

TEST(DualFunctions, ExpLog) {
  const D1 e = exp(D1::seeded(0.6931471805599453, 0));  // exp(ln 2) = 2, derivative exp(ln 2) = 2
  EXPECT_NEAR(e.v, 2.0, kTol);
  EXPECT_NEAR(e.d[0], 2.0, kTol);
  const D1 l = log(D1::seeded(4.0, 0));  // ln 4 = 1.3862943611198906, 1/4 = 0.25
  EXPECT_NEAR(l.v, 1.3862943611198906, kTol);
  EXPECT_NEAR(l.d[0], 0.25, kTol);
  const D1 l10 = log10(D1::seeded(100.0, 0));  // 2, 1/(100 ln 10) = 0.004342944819032518
  EXPECT_NEAR(l10.v, 2.0, kTol);
  EXPECT_NEAR(l10.d[0], 0.004342944819032518, kTol);
}

TEST(DualFunctions, Sqrt) {
  const D1 r = sqrt(D1::seeded(9.0, 0));  // 3, 1/(2*3) = 1/6
  EXPECT_NEAR(r.v, 3.0, kTol);
  EXPECT_NEAR(r.d[0], 1.0 / 6.0, kTol);
  const D1 q = sqrt(D1::seeded(0.25, 0, 2.0));  // 0.5, seed 2 * 1/(2*0.5) = 2
  EXPECT_NEAR(q.v, 0.5, kTol);
  EXPECT_NEAR(q.d[0], 2.0, kTol);
}

TEST(DualFunctions, PowConstantExponent) {
  const D1 a = pow(D1::seeded(2.0, 0), 3.0);  // 8, 3 x^2 = 12
  EXPECT_NEAR(a.v, 8.0, kTol);
  EXPECT_NEAR(a.d[0], 12.0, kTol);
  const D1 b = pow(D1::seeded(4.0, 0), 0.5);  // 2, 0.5 x^-0.5 = 0.25
  EXPECT_NEAR(b.v, 2.0, kTol);
  EXPECT_NEAR(b.d[0], 0.25, kTol);
  const D1 c = pow(D1::seeded(2.0, 0), -1.0);  // 0.5, -x^-2 = -0.25
  EXPECT_NEAR(c.v, 0.5, kTol);
  EXPECT_NEAR(c.d[0], -0.25, kTol);
  const D1 z = pow(D1::seeded(3.0, 0), 0.0);  // 1, derivative 0
  EXPECT_EQ(z.v, 1.0);
  EXPECT_EQ(z.d[0], 0.0);
  const D1 z0 = pow(D1::seeded(0.0, 0), 0.0);  // 0^0 = 1 with derivative 0 (no 0 * inf = NaN)
  EXPECT_EQ(z0.v, 1.0);
  EXPECT_EQ(z0.d[0], 0.0);
}

TEST(DualFunctions, PowDualExponent) {
  // f = x^y at (2, 3): 8; df/dx = y x^(y-1) = 3 * 4 = 12; df/dy = x^y ln x = 8 ln 2 = 5.545177444479562.
  const D2 f = pow(D2::seeded(2.0, 0), D2::seeded(3.0, 1));
  EXPECT_NEAR(f.v, 8.0, 1e-13);
  EXPECT_NEAR(f.d[0], 12.0, 1e-13);
  EXPECT_NEAR(f.d[1], 5.545177444479562, 1e-13);
  // g = 2^p at p = 3: 8, d/dp = 2^p ln 2 = 5.545177444479562.
  const D1 g = pow(2.0, D1::seeded(3.0, 0));
  EXPECT_NEAR(g.v, 8.0, 1e-13);
  EXPECT_NEAR(g.d[0], 5.545177444479562, 1e-13);
}

TEST(DualFunctions, Tanh) {
  const D1 a = tanh(D1::seeded(0.0, 0));  // 0, 1 - 0 = 1
  EXPECT_NEAR(a.v, 0.0, kTol);
  EXPECT_NEAR(a.d[0], 1.0, kTol);
  // tanh(ln 2) = (4 - 1)/(4 + 1) = 0.6, derivative 1 - 0.36 = 0.64.
  const D1 b = tanh(D1::seeded(0.6931471805599453, 0));
  EXPECT_NEAR(b.v, 0.6, kTol);
  EXPECT_NEAR(b.d[0], 0.64, kTol);
}

TEST(DualFunctions, AtanAsinAcos) {
  const D1 a = atan(D1::seeded(1.0, 0));  // pi/4, 1/(1 + 1) = 0.5
  EXPECT_NEAR(a.v, 0.7853981633974483, kTol);
  EXPECT_NEAR(a.d[0], 0.5, kTol);
  const D1 b = atan(D1::seeded(std::sqrt(3.0), 0));  // pi/3, 1/(1 + 3) = 0.25
  EXPECT_NEAR(b.v, 1.0471975511965976, kTol);
  EXPECT_NEAR(b.d[0], 0.25, kTol);
  const D1 s = asin(D1::seeded(0.5, 0));  // pi/6, 1/sqrt(1 - 0.25) = 2/sqrt(3) = 1.1547005383792517
  EXPECT_NEAR(s.v, 0.5235987755982988, kTol);
  EXPECT_NEAR(s.d[0], 1.1547005383792517, kTol);
  const D1 c = acos(D1::seeded(0.5, 0));  // pi/3, -2/sqrt(3)
  EXPECT_NEAR(c.v, 1.0471975511965976, kTol);
  EXPECT_NEAR(c.d[0], -1.1547005383792517, kTol);
}

TEST(DualFunctions, Atan2) {
  // atan2(y, x): d/dy = x/(x^2+y^2), d/dx = -y/(x^2+y^2).
  // (y, x) = (1, 1): pi/4; d/dy = 1/2 = 0.5, d/dx = -1/2 = -0.5.
  const D2 a = atan2(D2::seeded(1.0, 0), D2::seeded(1.0, 1));
  EXPECT_NEAR(a.v, 0.7853981633974483, kTol);
  EXPECT_NEAR(a.d[0], 0.5, kTol);
  EXPECT_NEAR(a.d[1], -0.5, kTol);
  // (y, x) = (3, -4), second quadrant: pi - atan(3/4) = 2.498091544796509; r^2 = 25;
  // d/dy = -4/25 = -0.16, d/dx = -3/25 = -0.12.
  const D2 b = atan2(D2::seeded(3.0, 0), D2::seeded(-4.0, 1));
  EXPECT_NEAR(b.v, 2.498091544796509, kTol);
  EXPECT_NEAR(b.d[0], -0.16, kTol);
  EXPECT_NEAR(b.d[1], -0.12, kTol);
}

TEST(DualFunctions, AbsHypotMinMax) {
  const D1 a = abs(D1::seeded(-2.0, 0));  // 2, derivative -1
  EXPECT_EQ(a.v, 2.0);
  EXPECT_EQ(a.d[0], -1.0);
  const D1 b = fabs(D1::seeded(3.0, 0));  // 3, derivative 1
  EXPECT_EQ(b.v, 3.0);
  EXPECT_EQ(b.d[0], 1.0);
  // hypot(3, 4) = 5; d/dx = x/5 = 0.6, d/dy = y/5 = 0.8.
  const D2 h = hypot(D2::seeded(3.0, 0), D2::seeded(4.0, 1));
  EXPECT_NEAR(h.v, 5.0, kTol);
  EXPECT_NEAR(h.d[0], 0.6, kTol);
  EXPECT_NEAR(h.d[1], 0.8, kTol);
  const D2 x = D2::seeded(1.0, 0), y = D2::seeded(2.0, 1);
  const D2 lo = min(x, y), hi = max(x, y);  // min picks x (grad (1,0)), max picks y (grad (0,1))
  EXPECT_EQ(lo.v, 1.0);
  EXPECT_EQ(lo.d[0], 1.0);
  EXPECT_EQ(lo.d[1], 0.0);
  EXPECT_EQ(hi.v, 2.0);
  EXPECT_EQ(hi.d[0], 0.0);
  EXPECT_EQ(hi.d[1], 1.0);
}

// ---------------------------------------------------------------------------------------------
// Several directions at once, composition
// ---------------------------------------------------------------------------------------------

TEST(DualDirections, GradientOfThreeVariableFunction) {
  // f = x*y + x*sin(z) at (2, 3, 0): value 6 + 0 = 6;
  //   df/dx = y + sin z = 3, df/dy = x = 2, df/dz = x cos z = 2.
  const D3 x = D3::seeded(2.0, 0), y = D3::seeded(3.0, 1), z = D3::seeded(0.0, 2);
  const D3 f = x * y + x * sin(z);
  EXPECT_NEAR(f.v, 6.0, kTol);
  EXPECT_NEAR(f.d[0], 3.0, kTol);
  EXPECT_NEAR(f.d[1], 2.0, kTol);
  EXPECT_NEAR(f.d[2], 2.0, kTol);
}

TEST(DualDirections, ChainRuleComposition) {
  // g = exp(x*y) / (1 + y^2) at (1, 0): value e^0/1 = 1;
  //   dg/dx = y e^(xy)/(1+y^2) = 0;
  //   dg/dy = x e^(xy)/(1+y^2) - e^(xy) 2y/(1+y^2)^2 = 1 - 0 = 1.
  const D2 x = D2::seeded(1.0, 0), y = D2::seeded(0.0, 1);
  const D2 g = exp(x * y) / (1.0 + y * y);
  EXPECT_NEAR(g.v, 1.0, kTol);
  EXPECT_NEAR(g.d[0], 0.0, kTol);
  EXPECT_NEAR(g.d[1], 1.0, kTol);
  // h = sqrt(x) * log(y) at (4, e): value 2 * 1 = 2; dh/dx = log(y)/(2 sqrt x) = 1/4 = 0.25;
  //   dh/dy = sqrt(x)/y = 2/e = 0.7357588823428847.
  const D2 h = sqrt(D2::seeded(4.0, 0)) * log(D2::seeded(2.718281828459045, 1));
  EXPECT_NEAR(h.v, 2.0, kTol);
  EXPECT_NEAR(h.d[0], 0.25, kTol);
  EXPECT_NEAR(h.d[1], 0.7357588823428847, kTol);
}

TEST(DualDirections, SeedScalesEachDirectionIndependently) {
  // x seeded with (2, 0, 5): sin(x) at x = 0 -> derivative cos(0) * seed = (2, 0, 5).
  D3 x(0.0);
  x.d = {2.0, 0.0, 5.0};
  const D3 s = sin(x);
  EXPECT_NEAR(s.v, 0.0, kTol);
  EXPECT_NEAR(s.d[0], 2.0, kTol);
  EXPECT_NEAR(s.d[1], 0.0, kTol);
  EXPECT_NEAR(s.d[2], 5.0, kTol);
}

// ---------------------------------------------------------------------------------------------
// scalar_math.h
// ---------------------------------------------------------------------------------------------

TEST(DualScalarMath, SameCallOnDoubleAndDual) {
  EXPECT_NEAR(smath::sin(kPi / 6.0), 0.5, kTol);
  EXPECT_NEAR(smath::pow(2.0, 3.0), 8.0, kTol);
  EXPECT_NEAR(smath::atan2(1.0, 1.0), 0.7853981633974483, kTol);
  EXPECT_EQ(smath::abs(-2.5), 2.5);
  const D1 s = smath::sin(D1::seeded(kPi / 6.0, 0));  // same as DualFunctions.SinCosTan
  EXPECT_NEAR(s.v, 0.5, kTol);
  EXPECT_NEAR(s.d[0], 0.8660254037844386, kTol);
  const D1 p = smath::pow(D1::seeded(2.0, 0), 3.0);  // 8, 12
  EXPECT_NEAR(p.v, 8.0, kTol);
  EXPECT_NEAR(p.d[0], 12.0, kTol);
}

TEST(DualScalarMath, SquareSmoothSignSmoothAbs) {
  EXPECT_EQ(smath::square(3.0), 9.0);
  const D1 q = smath::square(D1::seeded(3.0, 0));  // 9, 2x = 6
  EXPECT_EQ(q.v, 9.0);
  EXPECT_EQ(q.d[0], 6.0);
  // smooth_sign(x, eps) = tanh(x/eps): at 0 value 0, derivative 1/eps = 10 for eps = 0.1.
  const D1 sg = smath::smooth_sign(D1::seeded(0.0, 0), 0.1);
  EXPECT_NEAR(sg.v, 0.0, kTol);
  EXPECT_NEAR(sg.d[0], 10.0, 1e-13);
  // At x = eps ln 2 (tanh = 0.6): smooth_sign = 0.6, derivative (1 - 0.36)/eps = 6.4.
  const double eps = 0.1, x0 = 0.1 * 0.6931471805599453;
  const D1 sg2 = smath::smooth_sign(D1::seeded(x0, 0), eps);
  EXPECT_NEAR(sg2.v, 0.6, kTol);
  EXPECT_NEAR(sg2.d[0], 6.4, 1e-13);
  // smooth_abs = x tanh(x/eps): value 0.1 ln2 * 0.6 = 0.04158883083359671;
  // derivative tanh + (x/eps)(1 - tanh^2) = 0.6 + ln2 * 0.64 = 1.0436141955583649.
  const D1 sa = smath::smooth_abs(D1::seeded(x0, 0), eps);
  EXPECT_NEAR(sa.v, 0.04158883083359671, kTol);
  EXPECT_NEAR(sa.d[0], 1.0436141955583649, 1e-13);
  // Far from zero smooth_abs is |x| to within eps: |-5| with tanh(50) = 1 - 7.4e-44 ~ 1.
  EXPECT_NEAR(smath::smooth_abs(-5.0, eps), 5.0, kTol);
  EXPECT_NEAR(smath::smooth_sign(-5.0, eps), -1.0, kTol);
}

}  // namespace
}  // namespace edrive
