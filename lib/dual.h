// Forward-mode dual number with a fixed number of derivative directions.
// The framework instantiates every component residual on Dual<N> to obtain exact local
// Jacobian blocks (dF/dy + cj dF/dy') and parameter sensitivities dF/dp in one code path.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace edrive {

template <std::size_t N>
struct Dual {
  static constexpr std::size_t directions = N;
  double v = 0.0;
  std::array<double, N> d{};

  constexpr Dual() = default;
  constexpr Dual(double value) : v(value) {}  // NOLINT: implicit from constants is intended
  static Dual seeded(double value, std::size_t dir, double seed = 1.0) {
    Dual x(value);
    x.d[dir] = seed;
    return x;
  }

  Dual& operator+=(const Dual& o) { v += o.v; for (std::size_t i = 0; i < N; ++i) d[i] += o.d[i]; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; for (std::size_t i = 0; i < N; ++i) d[i] -= o.d[i]; return *this; }
  Dual& operator*=(const Dual& o) {
    for (std::size_t i = 0; i < N; ++i) d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    const double q = v * inv;
    for (std::size_t i = 0; i < N; ++i) d[i] = (d[i] - q * o.d[i]) * inv;
    v = q;
    return *this;
  }
  Dual& operator+=(double o) { v += o; return *this; }
  Dual& operator-=(double o) { v -= o; return *this; }
  Dual& operator*=(double o) { v *= o; for (auto& x : d) x *= o; return *this; }
  Dual& operator/=(double o) { return *this *= (1.0 / o); }
};

// Chain rule helper: f(x) with value fv and derivative df/dx = dv.
template <std::size_t N>
inline Dual<N> chain(const Dual<N>& x, double fv, double dv) {
  Dual<N> r(fv);
  for (std::size_t i = 0; i < N; ++i) r.d[i] = dv * x.d[i];
  return r;
}

template <std::size_t N> inline Dual<N> operator+(Dual<N> a, const Dual<N>& b) { return a += b; }
template <std::size_t N> inline Dual<N> operator-(Dual<N> a, const Dual<N>& b) { return a -= b; }
template <std::size_t N> inline Dual<N> operator*(Dual<N> a, const Dual<N>& b) { return a *= b; }
template <std::size_t N> inline Dual<N> operator/(Dual<N> a, const Dual<N>& b) { return a /= b; }
template <std::size_t N> inline Dual<N> operator+(Dual<N> a, double b) { return a += b; }
template <std::size_t N> inline Dual<N> operator-(Dual<N> a, double b) { return a -= b; }
template <std::size_t N> inline Dual<N> operator*(Dual<N> a, double b) { return a *= b; }
template <std::size_t N> inline Dual<N> operator/(Dual<N> a, double b) { return a /= b; }
template <std::size_t N> inline Dual<N> operator+(double a, Dual<N> b) { return b += a; }
template <std::size_t N> inline Dual<N> operator-(double a, const Dual<N>& b) { Dual<N> r(a); return r -= b; }
template <std::size_t N> inline Dual<N> operator*(double a, Dual<N> b) { return b *= a; }
template <std::size_t N> inline Dual<N> operator/(double a, const Dual<N>& b) { Dual<N> r(a); return r /= b; }
template <std::size_t N> inline Dual<N> operator-(Dual<N> a) { a.v = -a.v; for (auto& x : a.d) x = -x; return a; }
template <std::size_t N> inline Dual<N> operator+(const Dual<N>& a) { return a; }

// Comparisons act on the value only (branches select a formula; derivatives follow it).
#define EDRIVE_DUAL_CMP(op)                                                                    \
  template <std::size_t N> inline bool operator op(const Dual<N>& a, const Dual<N>& b) { return a.v op b.v; } \
  template <std::size_t N> inline bool operator op(const Dual<N>& a, double b) { return a.v op b; }           \
  template <std::size_t N> inline bool operator op(double a, const Dual<N>& b) { return a op b.v; }
EDRIVE_DUAL_CMP(<)
EDRIVE_DUAL_CMP(>)
EDRIVE_DUAL_CMP(<=)
EDRIVE_DUAL_CMP(>=)
EDRIVE_DUAL_CMP(==)
EDRIVE_DUAL_CMP(!=)
#undef EDRIVE_DUAL_CMP

template <std::size_t N> inline Dual<N> sin(const Dual<N>& x) { return chain(x, std::sin(x.v), std::cos(x.v)); }
template <std::size_t N> inline Dual<N> cos(const Dual<N>& x) { return chain(x, std::cos(x.v), -std::sin(x.v)); }
template <std::size_t N> inline Dual<N> tan(const Dual<N>& x) { const double t = std::tan(x.v); return chain(x, t, 1.0 + t * t); }
template <std::size_t N> inline Dual<N> exp(const Dual<N>& x) { const double e = std::exp(x.v); return chain(x, e, e); }
template <std::size_t N> inline Dual<N> log(const Dual<N>& x) { return chain(x, std::log(x.v), 1.0 / x.v); }
template <std::size_t N> inline Dual<N> log10(const Dual<N>& x) { return chain(x, std::log10(x.v), 1.0 / (x.v * std::log(10.0))); }
template <std::size_t N> inline Dual<N> sqrt(const Dual<N>& x) { const double s = std::sqrt(x.v); return chain(x, s, 0.5 / s); }
template <std::size_t N> inline Dual<N> tanh(const Dual<N>& x) { const double t = std::tanh(x.v); return chain(x, t, 1.0 - t * t); }
template <std::size_t N> inline Dual<N> atan(const Dual<N>& x) { return chain(x, std::atan(x.v), 1.0 / (1.0 + x.v * x.v)); }
template <std::size_t N> inline Dual<N> asin(const Dual<N>& x) { return chain(x, std::asin(x.v), 1.0 / std::sqrt(1.0 - x.v * x.v)); }
template <std::size_t N> inline Dual<N> acos(const Dual<N>& x) { return chain(x, std::acos(x.v), -1.0 / std::sqrt(1.0 - x.v * x.v)); }
template <std::size_t N> inline Dual<N> abs(const Dual<N>& x) { return x.v < 0.0 ? -x : x; }
template <std::size_t N> inline Dual<N> fabs(const Dual<N>& x) { return abs(x); }
template <std::size_t N> inline Dual<N> pow(const Dual<N>& x, double p) {
  const double fv = std::pow(x.v, p);
  return chain(x, fv, p == 0.0 ? 0.0 : p * std::pow(x.v, p - 1.0));
}
template <std::size_t N> inline Dual<N> pow(const Dual<N>& x, const Dual<N>& p) {
  // d(x^p) = p x^(p-1) dx + x^p ln(x) dp; the ln term only where the exponent carries a derivative, so a
  // constant exponent behaves like pow(x, double) (also for x <= 0).
  const double fv = std::pow(x.v, p.v);
  const double dx = p.v == 0.0 ? 0.0 : p.v * std::pow(x.v, p.v - 1.0);
  Dual<N> r(fv);
  bool exponent_varies = false;
  for (std::size_t i = 0; i < N; ++i) exponent_varies = exponent_varies || p.d[i] != 0.0;
  const double dp = exponent_varies ? fv * std::log(x.v) : 0.0;
  for (std::size_t i = 0; i < N; ++i) r.d[i] = dx * x.d[i] + (p.d[i] != 0.0 ? dp * p.d[i] : 0.0);
  return r;
}
template <std::size_t N> inline Dual<N> pow(double x, const Dual<N>& p) { return exp(p * std::log(x)); }
template <std::size_t N> inline Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<N> r(std::atan2(y.v, x.v));
  for (std::size_t i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <std::size_t N> inline Dual<N> hypot(const Dual<N>& x, const Dual<N>& y) { return sqrt(x * x + y * y); }
template <std::size_t N> inline Dual<N> min(const Dual<N>& a, const Dual<N>& b) { return a.v <= b.v ? a : b; }
template <std::size_t N> inline Dual<N> max(const Dual<N>& a, const Dual<N>& b) { return a.v >= b.v ? a : b; }
template <std::size_t N> inline bool isfinite(const Dual<N>& x) {
  if (!std::isfinite(x.v)) return false;
  for (double di : x.d) if (!std::isfinite(di)) return false;
  return true;
}

// Value of a scalar whatever its type: lets residual code branch or report on plain doubles.
inline double value_of(double x) { return x; }
template <std::size_t N> inline double value_of(const Dual<N>& x) { return x.v; }

// The dual types the framework evaluates residuals on (lib/component.h, Element): a component with at most
// kSmallDualDirections local slots takes one pass of the small dual; a larger one passes of the large dual, so
// a two-slot damper does not carry eight derivative directions (docs/performance.md).
inline constexpr std::size_t kSmallDualDirections = 4;
inline constexpr std::size_t kLargeDualDirections = 8;
using SmallDual = Dual<kSmallDualDirections>;
using LargeDual = Dual<kLargeDualDirections>;

}  // namespace edrive
