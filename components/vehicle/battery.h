// Battery as a constant source voltage U0 with an optional internal resistance R_i, driven by the electrical
// power the consumers draw (erad2450.md "Full vehicle": constant 340 V).
//   P = U0 I - R_i I^2   ->   I = 2 P / (U0 + sqrt(U0^2 - 4 R_i P))   (the root continuous through R_i = 0,
//                                                                      I = P / U0 for R_i = 0)
//   U = U0 - R_i I,   P_loss = R_i I^2,   dE/dt = U0 I  (E: energy drawn from the cells [J], < 0 when charged)
// Beyond the maximum power U0^2 / (4 R_i) the discriminant is held at 0 (I = U0 / (2 R_i)): the battery
// cannot deliver more, and warns (Component::warn). See docs/components/vehicle.md.
#pragma once

#include <type_traits>

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct BatterySpec {
  double U0_V = 340.0;   // erad2450.md
  double R_i_ohm = 0.0;  // erad2450.md: constant voltage, i.e. no internal resistance
  double E_start_J = 0.0;
};

class Battery final : public Element<Battery> {
 public:
  explicit Battery(const ComponentContext& ctx, const BatterySpec& spec = {});
  std::string type_name() const override;

  SignalInput P_el;      // electrical power drawn [W] (negative: charging)
  SignalOutput I;        // current [A] (positive: discharging)
  SignalOutput U;        // terminal voltage [V]
  SignalOutput P_loss;   // resistive loss [W]
  SignalOutput E;        // energy drawn from the cells [J] (differential)

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S& U0 = v(U0_);
    S disc = U0 * U0 - 4.0 * v(R_i_) * v(P_el);
    if (disc < 0.0) {
      if constexpr (std::is_same_v<S, double>)
        warn("power demand beyond the battery's maximum U0^2 / (4 R_i); current held at U0 / (2 R_i)", "P_el = {:.0f} W",
             v(P_el));
      disc = S(0.0);
    }
    const S i = 2.0 * v(P_el) / (U0 + sqrt(disc));
    r.output(I, i);
    r.output(U, U0 - v(R_i_) * i);
    r.output(P_loss, v(R_i_) * i * i);
    r[E] = v.der(E) - U0 * v(I);
  }

 private:
  ParamRef U0_, R_i_;
};

}  // namespace edrive
