// Energy meters for the vehicle's energy balance (issue 7): integrator states, so every term is integrated by
// the DAE solver to its tolerance instead of a quadrature of output samples.
//   SignSplitIntegrator   dE_pos/dt = max(u, 0),  dE_neg/dt = max(-u, 0)   (e.g. battery discharge / regeneration)
//   ProductIntegrator     dE/dt = u1 u2                                    (e.g. slope force x speed)
//   KineticWorkMeter      dE/dt = J w dw/dt (rotary port, J [kg m2]) or m v dv/dt (translational port, m [kg]):
//                         the work done on one inertia, integrated like every other term
// max() is an exact value branch (continuous, kink at u = 0), as the library's components use.
// Why the kinetic work is metered: BDF conserves linear invariants but not quadratic ones, so the state-based
// change J (w1^2 - w0^2) / 2 differs from the integrated power by the discretisation error, which accumulates over
// a cycle's many accelerations (~1e-4 of the battery energy at rtol 1e-5). With the work metered, the balance
// battery = sum of meters checks the model's energy accounting (every flow metered) to the corrector's
// tolerance; the state-based change is reported beside it as the integration error.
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

// The meter takes no torque (force); J (m) must equal the inertia's (mass's) value: the vehicle model copies it
// before each run (models/vehicle/kinetic_work_meters.h).
class KineticWorkMeter final : public Element<KineticWorkMeter> {
 public:
  enum class Motion { Rotary, Translational };
  KineticWorkMeter(const ComponentContext& ctx, Motion motion, double inertia, double nominal = 1e5);
  std::string type_name() const override;

  RotaryPort flange;          // Motion::Rotary
  TranslationalPort road;     // Motion::Translational
  SignalOutput E;             // work done on the inertia since the start [J]
  ParamRef inertia() const { return J_; }  // the copy of the body's J (m)

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S speed = motion_ == Motion::Rotary ? S(v(flange)) : S(v(road));
    const S accel = motion_ == Motion::Rotary ? S(v.der(flange)) : S(v.der(road));
    r[E] = v.der(E) - v(J_) * speed * accel;
  }

 private:
  Motion motion_;
  ParamRef J_;
};

}  // namespace edrive::vehicle
