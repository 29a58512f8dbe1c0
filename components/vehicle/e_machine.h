// Electric machine as a torque actuator: a torque-speed envelope for motoring and generating, a first-order
// torque lag, an optional efficiency map and the electrical power.
//   envelope   T_env(w) = min(T_max, P_max / |w|) * fade(|w|)      motoring (T w > 0): T_max, P_max
//                                                                   generating (T w < 0): T_max_gen, P_max_gen
//              fade = clamp((w_max - |w|) / dw_fade, 0, 1)       (torque falls to 0 at the speed limit)
//   lag        T_lag dtau_lag/dt + tau_lag = clamp(tau_ref, T_lo(w), T_hi(w))     (no wind-up beyond it)
//   torque     tau = clamp(tau_lag, T_lo(w), T_hi(w))            (the delivered torque is always inside)
//              w >= 0: T_hi = T_env,mot, T_lo = -T_env,gen;   w < 0: T_hi = T_env,gen, T_lo = -T_env,mot
//   flange     flange.tau = -tau (the machine drives its shaft; connect the rotor Inertia to `flange`)
//   losses     P_mech = tau w;  eta = map(|w|, |tau|) (1 without a map);
//              P_loss = P_mech (1/eta - 1) motoring, -P_mech (1 - eta) generating;  P_el = P_mech + P_loss
// Min and clamp are exact (value branches): continuous, with kinks at the envelope corners. Defaults:
// erad2450.md "Full vehicle" (245 kW, 626 N m, 16 500 rpm, efficiency 1 for gearbox studies).
// See docs/components/vehicle.md.
#pragma once

#include <optional>
#include <vector>

#include "components/vehicle/torque_power_limit.h"
#include "lib/component.h"
#include "lib/grid_table.h"
#include "lib/scalar_math.h"

namespace edrive {

struct EMachineSpec {
  double T_max_N_m = 626.0;     // erad2450.md
  double P_max_W = 245e3;       // erad2450.md
  double T_max_gen_N_m = 626.0; // generating: taken equal to motoring (erad2450.md gives one envelope)
  double P_max_gen_W = 245e3;
  double n_max_rpm = 16500.0;   // erad2450.md; converted w_max = n_max * pi / 30
  double fade_fraction = 0.01;  // dw_fade = fade_fraction * w_max (assumption)
  double T_lag_s = 0.01;        // torque lag (assumption: inverter current-loop response, not in erad2450.md)
  double tau_start_N_m = 0.0;
  // Optional efficiency map eta(|w| [rad/s], |tau| [N m]), row-major (tau fastest); empty: eta = 1.
  std::vector<double> eta_w_rad_s, eta_tau_N_m, eta_values;
};

class EMachine final : public Element<EMachine> {
 public:
  explicit EMachine(const ComponentContext& ctx, const EMachineSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange;
  SignalInput tau_ref;    // torque request [N m] (positive: drive in +w direction)
  SignalOutput tau;       // delivered torque [N m]
  SignalOutput P_el;      // electrical power drawn [W] (negative when regenerating)
  SignalOutput P_loss;    // machine loss [W] (0 without a map)
  ThermalPort heat_port;  // optional: the loss leaves here
  VarRef tau_lag;         // lag state [N m]

  // The envelope magnitude [N m] at speed |w| for (T_max, P_max), with the speed-limit fade.
  template <class S>
  S envelope(const S& aw, const S& T_max, const S& P_max, const S& w_max, const S& dw_fade) const {
    S t = vehicle::torque_power_limit(aw, T_max, P_max);
    const S fade = (w_max - aw) / dw_fade;
    if (fade < 1.0) t = fade > 0.0 ? S(t * fade) : S(0.0);
    return t;
  }

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S& w = v(flange);
    const S aw = abs(w);
    const S dw_fade = v(fade_) * v(w_max_);
    const S env_mot = envelope(aw, v(T_max_), v(P_max_), v(w_max_), dw_fade);
    const S env_gen = envelope(aw, v(T_max_gen_), v(P_max_gen_), v(w_max_), dw_fade);
    const S hi = w >= 0.0 ? env_mot : env_gen;
    const S lo = w >= 0.0 ? S(-env_gen) : S(-env_mot);
    r[lag_] = v(T_lag_) * v.der(tau_lag) + v(tau_lag) - clamp(S(v(tau_ref)), lo, hi);
    const S t = clamp(S(v(tau_lag)), lo, hi);
    const S p_mech = t * w;
    S p_loss(0.0);
    if (eta_) {
      const S eta = (*eta_)(aw, abs(t));
      p_loss = p_mech > 0.0 ? S(p_mech * (1.0 / eta - 1.0)) : S(-p_mech * (1.0 - eta));
    }
    r.flow(flange) -= t;
    r.flow(heat_port) -= p_loss;
    r.output(tau, t);
    r.output(P_el, p_mech + p_loss);
    r.output(P_loss, p_loss);
  }

 private:
  template <class S>
  static S clamp(const S& x, const S& lo, const S& hi) {
    return x > hi ? hi : (x < lo ? lo : x);
  }

  ParamRef T_max_, P_max_, T_max_gen_, P_max_gen_, w_max_, fade_, T_lag_;
  EqRef lag_;
  std::optional<Table2D> eta_;
};

}  // namespace edrive
