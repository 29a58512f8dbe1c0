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

}  // namespace edrive::smath
