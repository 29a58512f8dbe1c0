// Vehicle control unit: turns the driver's accelerate and brake commands (0..1) into the machine torque
// request and the friction-brake torque commands, with series regenerative braking (erad2450.md "Full
// vehicle": "the machine brakes first, friction brakes add the rest; max brake force m g mu = 24 525 N, 8240 Nm
// at the wheels; 70 % front / 30 % rear; regeneration limited to the rear-axle share and to 245 kW").
//   drive      tau_drive = a * T_env(w_m),   T_env = min(T_max, P_max / |w_m|)            [N m at the machine]
//   demand     T_dem   = b * F_brake_max * r_wheel                                        [N m at the wheels]
//   axles      T_front = k_f T_dem (friction only),  T_rear = (1 - k_f) T_dem
//   regen cap  T_cap   = i * min(T_max_gen, P_regen_max / |w_m|)                           [N m at the wheels]
//   fade       f = tanh(v / v_fade),  v = w_m r_wheel / i  (regeneration fades out towards standstill as f^2; the
//              sign follows the direction of travel, f |f|, so the machine never drives the car backwards. f^2
//              and f |f| have a continuous slope at v = 0, where |f| has a kink under the held car)
//   regen      T_regen = min(T_rear, T_cap) f^2   (the machine takes the rear share first, within its envelope)
//   rear fric  T_rear_fric = T_rear - T_regen, written T_rear (1 - f^2) while T_rear <= T_cap, so that it is
//              exactly 0 at speed (f^2 = 1 in double) instead of rounding noise on the brakes' max(T_cmd, 0)
//   request    tau_request = tau_drive - min(T_rear, T_cap) f |f| / i
//   outputs per wheel (two wheels per axle): T_brake_front = T_front / 2, T_brake_rear = T_rear_fric / 2.
// Lossless gearbox assumed between machine and wheels (i = total ratio, erad2450.md: 8.895). Commands above 1
// act as 1; below 0 they are not clamped: a released pedal's command rests at (or just above) 0, and a clamp
// there had Newton's iterates flip between its two slopes at every pedal change (IDA_CONV_FAIL; docs/vehicle.md
// "Solver settings"). The driver's commands are >= 0 by construction; a negative command from another source
// acts linearly (accelerate < 0 requests braking torque, brake < 0 is dropped by the brakes' max(T_cmd, 0) and
// reduces the regeneration). Min and clamp are exact value branches (continuous). See
// docs/components/vehicle.md.
#pragma once

#include "components/vehicle/torque_power_limit.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct VehicleControlUnitSpec {
  double T_max_N_m = 626.0;        // machine envelope, motoring (erad2450.md)
  double P_max_W = 245e3;          // (erad2450.md)
  double T_max_gen_N_m = 626.0;    // machine envelope, generating (taken equal)
  double P_regen_max_W = 245e3;    // regeneration power limit (erad2450.md: 245 kW)
  double i_total = 8.895;          // machine-to-wheel ratio (erad2450.md: overall ratio 8.895)
  double r_wheel_m = 0.336;        // (erad2450.md)
  double F_brake_max_N = 24525.0;  // m g mu = 2500 * 9.81 * 1 (erad2450.md)
  double front_share = 0.7;        // (erad2450.md: 70 % front / 30 % rear)
  double v_regen_fade_m_s = 0.5;   // regeneration fade-out speed scale (assumption)
};

class VehicleControlUnit final : public Element<VehicleControlUnit> {
 public:
  explicit VehicleControlUnit(const ComponentContext& ctx, const VehicleControlUnitSpec& spec = {});
  std::string type_name() const override;

  SignalInput accelerate;     // [1], 0..1
  SignalInput brake;          // [1], 0..1
  SignalInput w_m;            // machine speed [rad/s]
  SignalOutput tau_request;   // machine torque request [N m] (positive drive, negative regeneration)
  SignalOutput T_brake_front; // friction brake command per front wheel [N m]
  SignalOutput T_brake_rear;  // friction brake command per rear wheel [N m]
  SignalOutput T_demand;      // total brake demand at the wheels [N m]
  SignalOutput T_regen;       // regenerative braking torque at the wheels (magnitude) [N m]

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S a = at_most_one(S(v(accelerate)));
    const S b = at_most_one(S(v(brake)));
    const S aw = abs(v(w_m));
    const S t_env = vehicle::torque_power_limit(aw, v(T_max_), v(P_max_));
    const S cap_m = vehicle::torque_power_limit(aw, v(T_max_gen_), v(P_regen_max_));
    const S cap = v(i_) * cap_m;
    const S t_dem = b * v(F_brake_max_) * v(r_wheel_);
    const S t_front = v(front_share_) * t_dem;
    const S t_rear = (1.0 - v(front_share_)) * t_dem;
    const S t_rg = t_rear <= cap ? t_rear : cap;
    const S f = tanh(v(w_m) * v(r_wheel_) / (v(i_) * v(v_fade_)));
    const S f2 = f * f;
    const S t_regen = t_rg * f2;
    const S t_rear_fric = t_rear <= cap ? S(t_rear * (1.0 - f2)) : S(t_rear - t_regen);
    r.output(tau_request, a * t_env - t_rg * f * abs(f) / v(i_));
    r.output(T_brake_front, 0.5 * t_front);
    r.output(T_brake_rear, 0.5 * t_rear_fric);
    r.output(T_demand, t_dem);
    r.output(T_regen, t_regen);
  }

 private:
  template <class S>
  static S at_most_one(const S& x) {
    return x > 1.0 ? S(1.0) : x;
  }

  ParamRef T_max_, P_max_, T_max_gen_, P_regen_max_, i_, r_wheel_, F_brake_max_, front_share_, v_fade_;
};

}  // namespace edrive
