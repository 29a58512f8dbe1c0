// Longitudinal vehicle body: a point mass on a slope with rolling resistance and aerodynamic drag.
//   m dv/dt = F_road - F_roll - F_aero - F_slope                                            [N]
//   F_roll  = f_R(v) m g cos(alpha) tanh(v / v_eps),  f_R = f_R0 + f_R1 |v|/v_100 + f_R4 (v/v_100)^4
//   F_aero  = 0.5 rho c_d A v |v|,   F_slope = m g sin(alpha),   alpha = atan(slope / 100)
//   F_z     = m g cos(alpha) / n_wheels (static normal load per wheel, erad2450.md "Full vehicle":
//             "vertical load split equally over the four wheels")
// v_100 = 100 km/h = 100 / 3.6 m/s. The speed v is the across value of the `road` port (like Inertia: the body
// adds m dv/dt + resistances to the node's force balance, so v is the node's unknown and becomes
// differential). The wheels' rotational inertia is carried by the wheels (RigidWheel, Tyre), not here.
// Dissipated power P_loss = (F_roll + F_aero) v >= 0 (the slope force is conservative).
// See docs/components/vehicle.md.
#pragma once

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct VehicleBodySpec {
  // Defaults: erad2450.md, "Full vehicle" (SUV).
  double m_kg = 2500.0;
  double c_d = 0.35;
  double A_m2 = 2.65;
  double rho_kg_m3 = 1.18;
  double f_R0 = 0.007;
  double f_R1 = 0.002;
  double f_R4 = 0.0;
  double g_m_s2 = 9.81;
  double n_wheels = 4.0;
  double v_eps_m_s = 0.01;  // standstill regularisation of the rolling resistance (assumption)
  double v_start_m_s = 0.0;
  // Distance state x (dx/dt = v). Off by default: with it a moving vehicle has no steady state (the
  // steady-state solver's Jacobian is singular at x); switch it on for transient runs that want distance.
  bool track_distance = false;
};

class VehicleBody final : public Element<VehicleBody> {
 public:
  static constexpr double kV100 = 100.0 / 3.6;  // 100 km/h in m/s (boundary conversion 1/3.6)

  explicit VehicleBody(const ComponentContext& ctx, const VehicleBodySpec& spec = {});
  std::string type_name() const override;
  // The translation, m at the road speed (the wheels' rotation is the wheels').
  std::optional<KineticEnergyStorage> kinetic_energy_storage() const override;

  TranslationalPort road;  // tyre contact forces (positive into the body = propulsive)
  SignalInput slope;       // road gradient [%] (100 * tan(alpha)), uphill positive
  SignalOutput v_out;      // "v": body speed [m/s]
  SignalOutput F_roll, F_aero, F_slope, F_z;  // [N]; F_z per wheel
  SignalOutput P_loss;     // rolling + aero dissipated power [W]
  VarRef x;                // distance travelled [m] (differential, dx/dt = v), only with spec.track_distance

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S& vel = v(road);
    const S& eps = v(v_eps_);
    const S sgn = tanh(vel / eps);  // smooth sign; |v| ~ v sgn
    const S tan_a = v(slope) / 100.0;
    const S sec_a = sqrt(1.0 + tan_a * tan_a);
    const S cos_a = 1.0 / sec_a;
    const S sin_a = tan_a / sec_a;
    const S mg = v(m_) * v(g_);
    const S u = vel / kV100;
    const S f_R = v(f_R0_) + v(f_R1_) * u * sgn + v(f_R4_) * square(square(u));
    const S fr = f_R * mg * cos_a * sgn;
    const S fa = 0.5 * v(rho_) * v(c_d_) * v(A_) * vel * vel * sgn;
    const S fs = mg * sin_a;
    r.flow(road) += v(m_) * v.der(road) + fr + fa + fs;
    if (track_distance_) r[kinematics_] = v.der(x) - vel;
    r.output(v_out, vel);
    r.output(F_roll, fr);
    r.output(F_aero, fa);
    r.output(F_slope, fs);
    r.output(F_z, mg * cos_a / v(n_wheels_));
    r.output(P_loss, (fr + fa) * vel);
  }

 private:
  ParamRef m_, c_d_, A_, rho_, f_R0_, f_R1_, f_R4_, g_, n_wheels_, v_eps_;
  bool track_distance_;
  EqRef kinematics_;
};

}  // namespace edrive
