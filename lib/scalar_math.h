// Math functions usable on double and on Dual in residual templates: write `using namespace edrive::smath;`
// is not needed; call edrive::smath::xxx or rely on ADL for Dual and these overloads for double.
#pragma once

#include <algorithm>
#include <cmath>

#include "lib/dual.h"

namespace edrive::smath {

using std::abs;
using std::acos;
using std::asin;
using std::atan;
using std::atan2;
using std::cos;
using std::exp;
using std::log;
using std::log10;
using std::pow;
using std::sin;
using std::sqrt;
using std::tan;
using std::tanh;
using edrive::abs;
using edrive::acos;
using edrive::asin;
using edrive::atan;
using edrive::atan2;
using edrive::cos;
using edrive::exp;
using edrive::log;
using edrive::log10;
using edrive::pow;
using edrive::sin;
using edrive::sqrt;
using edrive::tan;
using edrive::tanh;

// Smooth sign: tanh(x / eps). Used to regularise Coulomb-like losses at zero speed (physics.md 0, 11).
template <class S>
inline S smooth_sign(const S& x, double eps) {
  return tanh(x / eps);
}

// Smooth |x| = x tanh(x/eps): C-infinity, exact to within eps for |x| >> eps.
template <class S>
inline S smooth_abs(const S& x, double eps) {
  return x * tanh(x / eps);
}

// Smooth positive part max(x, 0) ~ (x + sqrt(x^2 + eps^2)) / 2: C-infinity, eps/2 at x = 0, within eps^2 / (4 |x|)
// of max(x, 0) for |x| >> eps. For switching laws that sit inside Newton's iteration (a kink there can make the
// corrector cycle across it).
template <class S, class E>
inline S smooth_pos(const S& x, const E& eps) {
  return 0.5 * (x + sqrt(x * x + eps * eps));
}

template <class S>
inline S square(const S& x) {
  return x * x;
}

// Smooth limits: C-infinity stand-ins for max() and min() inside residuals, where a kink can make Newton's
// corrector cycle across it (physics.md 11). Two families, which round differently and are therefore both kept:
// the power mean (mesh laws: a relative error that vanishes fast away from the limit) and the softplus (sump,
// churning, the oil-temperature clamp: an absolute error that vanishes exponentially).

// Order p of the power-mean floor and cap (the shape of the regularisation, not a physical coefficient).
inline constexpr double kSmoothClampOrder = 8.0;

// Smooth max(x, lo) for x >= 0, lo > 0: the power mean (x^p + lo^p)^(1/p), p = 8. C-infinity in x and lo
// (the sum stays >= lo^p > 0). Never below max(x, lo); at x = lo it is 2^(1/8) lo = 1.0905 lo, and for x > lo
// it exceeds x by a relative (1 + (lo/x)^p)^(1/p) - 1 < (lo/x)^p / p (below 1e-6 once x > 4.4 lo).
template <class S>
S smooth_floor(const S& x, const S& lo) {
  return pow(pow(x, kSmoothClampOrder) + pow(lo, kSmoothClampOrder), 1.0 / kSmoothClampOrder);
}

// Smooth min(x, hi) for x >= 0, hi > 0: x / (1 + (x/hi)^p)^(1/p), p = 8. C-infinity in x and hi. Never above
// min(x, hi); at x = hi it is 2^(-1/8) hi = 0.917 hi, below hi it falls short of x by a relative
// 1 - (1 + (x/hi)^p)^(-1/p) < (x/hi)^p / p (below 1e-6 once x < 0.23 hi), and above hi it tends to hi.
template <class S>
S smooth_cap(const S& x, const S& hi) {
  return x * pow(1.0 + pow(x / hi, kSmoothClampOrder), -1.0 / kSmoothClampOrder);
}

// The softplus log(1 + exp(z)), a smooth max(z, 0). C-infinity (the two branches, which avoid overflowing exp,
// are the same analytic function). Always above max(z, 0), by log(1 + exp(-|z|)) < exp(-|z|): log 2 at z = 0,
// below 1e-16 once |z| > 37.
template <class S>
S softplus(const S& z) {
  if (value_of(z) > 0.0) return z + log(1.0 + exp(-z));
  return log(1.0 + exp(z));
}

// A softplus of width w: w log(1 + exp(x/w)), a smooth max(x, 0), evaluated as x + w log(1 + exp(-x/w)) for
// x > 0. C-infinity; above max(x, 0) by less than w exp(-|x|/w) (w log 2 at x = 0). Mathematically
// softplus_floor(x, 0, w), but rounded differently (the mesh laws and the gear pair's oil clamp use this one).
template <class S>
S scaled_softplus(const S& x, const S& w) {
  const S z = x / w;
  if (value_of(z) > 0.0) return x + w * log(1.0 + exp(-z));
  return w * log(1.0 + exp(z));
}

// Smooth max(x, lo) of width w: lo + w softplus((x - lo)/w). C-infinity; above max(x, lo) by less than
// w exp(-|x - lo|/w) (w log 2 at x = lo), so equal to x to double precision once x - lo > ~37 w.
template <class S, class L, class W>
S softplus_floor(const S& x, const L& lo, const W& w) {
  return lo + w * softplus((x - lo) / w);
}

// Smooth min(x, hi) of width w: hi - w softplus((hi - x)/w). C-infinity; below min(x, hi) by less than
// w exp(-|x - hi|/w) (w log 2 at x = hi).
template <class S, class H, class W>
S softplus_cap(const S& x, const H& hi, const W& w) {
  return hi - w * softplus((hi - x) / w);
}

}  // namespace edrive::smath
