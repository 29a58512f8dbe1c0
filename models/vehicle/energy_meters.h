// Energy meters for the vehicle's energy balance (issue 7): integrator states, so every term is integrated by
// the DAE solver to its tolerance instead of a quadrature of output samples.
//   SignSplitIntegrator   dE_pos/dt = max(u, 0),  dE_neg/dt = max(-u, 0)   (e.g. battery discharge / regeneration)
//   ProductIntegrator     dE/dt = u1 u2                                    (e.g. slope force x speed)
// max() is an exact value branch (continuous, kink at u = 0), as the library's components use.
#pragma once

#include "lib/component.h"

namespace edrive::vehicle {

class SignSplitIntegrator final : public Element<SignSplitIntegrator> {
 public:
  explicit SignSplitIntegrator(const ComponentContext& ctx, double nominal = 1e5);
  std::string type_name() const override;

  SignalInput u;
  SignalOutput pos;  // integral of the positive part
  SignalOutput neg;  // integral of the negative part's magnitude (>= 0)

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S& x = v(u);
    r[pos] = v.der(pos) - (x > 0.0 ? x : S(0.0));
    r[neg] = v.der(neg) - (x < 0.0 ? S(-x) : S(0.0));
  }
};

class ProductIntegrator final : public Element<ProductIntegrator> {
 public:
  explicit ProductIntegrator(const ComponentContext& ctx, double nominal = 1e5);
  std::string type_name() const override;

  SignalInput u1, u2;
  SignalOutput y;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r[y] = v.der(y) - v(u1) * v(u2);
  }
};

}  // namespace edrive::vehicle
