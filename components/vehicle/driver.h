// Driver: PI speed tracking with anticipation (feed-forward), accelerate and brake commands in 0..1 through a
// first-order lag each, the accelerate command cut when braking (erad2450.md "Full vehicle": "PI speed
// controller with feed-forward; proportional gains 2 (accelerate) and 0.3 (brake); acceleration command 0..1
// scales the machine's max torque; a first-order lag on the command against drive-line oscillation; the
// accelerate command is cut when braking exceeds 1e-4").
// Signed command c (c > 0 accelerate, c < 0 brake), e = v_ref - v [m/s]:
//   feed-forward F_ff = m_eff a_ref + F_road(v_ref),  F_road = f_R m g tanh(v/v_eps) + 0.5 rho c_d A v |v|
//                c_ff = F_ff / F_env(v) if F_ff >= 0 (F_env = min(F_drive_max, P_drive_max / |v|)),
//                       F_ff / F_brake_max otherwise
//   PI           c0 = c_ff + x_i - b_hold exp(-(v_ref / v_hold)^2);  c_a = c0 + K_acc e,  c_b = c0 + K_brk e
//                (the hold term: the brake stays pressed while the target is at rest)
//                c = pos(c_a) - pos(-max(c_a, c_b)),  pos(x) = (x + sqrt(x^2 + c_eps^2)) / 2 (smooth max(x, 0))
//                (the gain of the side the command is on, a dead band between the sides; when the car is slower
//                than the target (e > 0) the brake side keeps the accelerate gain, so c is continuous; max(c_a, c_b)
//                is smoothed the same way. c_eps -> 0 gives the sharp law; the smooth corners keep Newton's
//                iterates from flipping across a kink at a brake onset, which stopped runs at IDA_CONV_FAIL)
//   integrator   dx_i/dt = K_i e + (sat(c) - c) / T_aw     (back-calculation anti-windup), sat = clamp(-1, 1)
//   lags         T_f dA/dt + A = pos(sat(c)),   T_f dB/dt + B = pos(-sat(c))   (each within c_eps^2 / (4 |c|) of
//                its sharp value away from c = 0; c_eps / 2 at c = 0)
//   outputs      brake = B,  accelerate = A (1 - S(clamp(B / b_cut, 0, 1))),  S(x) = x^2 (3 - 2 x) (C1 fade; = 0 once
//                B >= b_cut)
// K_acc, K_brk are in command per (m/s), K_i in command per m. a_ref (anticipation) is supplied by the
// caller, e.g. the cycle's dv_ref/dt or a look-ahead difference. See docs/components/vehicle.md.
#pragma once

#include "components/vehicle/torque_power_limit.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct DriverSpec {
  // Gains: erad2450.md (2 accelerate, 0.3 brake, command per m/s); K_i, T_aw, T_f: assumptions.
  double K_acc = 2.0;
  double K_brk = 0.3;
  double K_i = 0.2;
  double T_aw_s = 0.1;
  double T_f_s = 0.05;
  double b_cut = 1e-4;  // erad2450.md
  // Width of the smooth corners of the switching law (dead band, lag inputs) [1] (assumption: 0.1 % of the
  // command, 16.6 N of tractive force).
  double c_eps = 1e-3;
  // Standstill hold (assumption): brake command b_hold while the target speed is 0, faded out as
  // exp(-(v_ref / v_hold)^2). 0.1 = 2452 N, holds the car on slopes up to 10 %.
  double b_hold = 0.1;
  double v_hold_m_s = 0.1;
  // Feed-forward vehicle data (erad2450.md "Full vehicle"). m_eff = m + 4 J_w / r^2 + J_rotor i^2 / r^2
  // = 2500 + 4 * 1.8 / 0.336^2 + 0.072 * 8.895^2 / 0.336^2 = 2500 + 63.8 + 50.5 = 2614.2 kg.
  double m_eff_kg = 2614.2;
  double m_kg = 2500.0;
  double g_m_s2 = 9.81;
  double f_R0 = 0.007;
  double f_R1 = 0.002;
  double c_d = 0.35;
  double A_m2 = 2.65;
  double rho_kg_m3 = 1.18;
  double v_eps_m_s = 0.01;
  // F_drive_max = T_max i / r = 626 * 8.895 / 0.336 = 16 572.2 N; P_drive_max = 245 kW (lossless drive line);
  // F_brake_max = m g mu = 24 525 N.
  double F_drive_max_N = 626.0 * 8.895 / 0.336;
  double P_drive_max_W = 245e3;
  double F_brake_max_N = 24525.0;
};

class Driver final : public Element<Driver> {
 public:
  explicit Driver(const ComponentContext& ctx, const DriverSpec& spec = {});
  std::string type_name() const override;

  SignalInput v_ref;        // target speed [m/s]
  SignalInput a_ref;        // target acceleration (anticipation) [m/s2]
  SignalInput v;            // actual speed [m/s]
  SignalOutput accelerate;  // [1], 0..1
  SignalOutput brake;       // [1], 0..1
  VarRef x_i, A, B;         // integrator, accelerate and brake lag states [1]

  template <class S>
  void residual(const LocalView<S>& lv, LocalResidual<S>& r) const {
    using namespace smath;
    const S& vr = lv(v_ref);
    const S& vv = lv(v);
    const S sgn = tanh(vr / lv(v_eps_));
    const S f_R = lv(f_R0_) + lv(f_R1_) * vr * sgn / (100.0 / 3.6);
    const S f_road = f_R * lv(m_) * lv(g_) * sgn + 0.5 * lv(rho_) * lv(c_d_) * lv(A_) * vr * vr * sgn;
    const S f_ff = lv(m_eff_) * lv(a_ref) + f_road;
    const S av = abs(vv);
    const S f_env = vehicle::torque_power_limit(av, lv(F_drive_max_), lv(P_drive_max_));
    const S c_ff = f_ff >= 0.0 ? S(f_ff / f_env) : S(f_ff / lv(F_brake_max_));
    const S e = vr - vv;
    // Standstill hold: with the target at rest the driver keeps the brake pressed (b_hold, faded out within
    // v_hold of v_ref = 0, a function of the target only), so the stopped car is held instead of balancing two
    // pedals at the ~c_eps level of the smooth corners (which let it creep and cost the solver steps).
    const S hold = lv(b_hold_) * exp(-square(vr / lv(v_hold_)));
    const S c0 = c_ff + lv(x_i) - hold;
    const S c_a = c0 + lv(K_acc_) * e;
    const S c_b = c0 + lv(K_brk_) * e;
    // Dead band between the sides, smooth: c = pos(c_a) - pos(-max(c_a, c_b)), pos(x) = smooth max(x, 0) of width
    // c_eps. For e <= 0 this is "c_a if >= 0, c_b if <= 0, else 0"; for e > 0 (the car slower than the target)
    // the brake side keeps the accelerate gain (less braking), so c is continuous; and with the smooth corners
    // c is C-infinity, so no corrector iterate flips across a kink at a brake onset.
    const S ce = lv(c_eps_);
    const S c_b_side = c_b + smooth_pos(S(c_a - c_b), ce);  // smooth max(c_a, c_b)
    const S c = smooth_pos(c_a, ce) - smooth_pos(S(-c_b_side), ce);
    const S c_sat = c > 1.0 ? S(1.0) : (c < -1.0 ? S(-1.0) : c);
    r[integrator_] = lv.der(x_i) - lv(K_i_) * e - (c_sat - c) / lv(T_aw_);
    r[lag_a_] = lv(T_f_) * lv.der(A) + lv(A) - smooth_pos(c_sat, ce);
    r[lag_b_] = lv(T_f_) * lv.der(B) + lv(B) - smooth_pos(S(-c_sat), ce);
    // C1 fade (smoothstep over B in [0, b_cut]) instead of a linear ramp: the ramp's two kinks sit at the brake
    // onset, where a corrector iterate flipping across a kink of slope 1/b_cut = 1e4 stalls Newton.
    const S xb = lv(B) / lv(b_cut_);
    const S xc = xb > 1.0 ? S(1.0) : (xb < 0.0 ? S(0.0) : xb);
    const S cut = 1.0 - xc * xc * (3.0 - 2.0 * xc);
    r.output(accelerate, lv(A) * cut);
    r.output(brake, lv(B));
  }

 private:
  ParamRef K_acc_, K_brk_, K_i_, T_aw_, T_f_, b_cut_, c_eps_, b_hold_, v_hold_, m_eff_, m_, g_, f_R0_, f_R1_, c_d_, A_, rho_, v_eps_,
      F_drive_max_, P_drive_max_, F_brake_max_;
  EqRef integrator_, lag_a_, lag_b_;
};

}  // namespace edrive
