#include "components/vehicle/driver.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Driver::Driver(const ComponentContext& ctx, const DriverSpec& spec) : Element(ctx) {
  K_acc_ = parameter("K_acc", "1/(m/s)", spec.K_acc, Range::non_negative(), "proportional gain, accelerate (erad2450.md: 2)");
  K_brk_ = parameter("K_brk", "1/(m/s)", spec.K_brk, Range::non_negative(), "proportional gain, brake (erad2450.md: 0.3)");
  K_i_ = parameter("K_i", "1/m", spec.K_i, Range::non_negative(), "integral gain (assumption)");
  T_aw_ = parameter("T_aw", "s", spec.T_aw_s, Range::positive(), "anti-windup back-calculation time");
  T_f_ = parameter("T_f", "s", spec.T_f_s, Range::positive(), "command lag against drive-line oscillation (assumption)");
  b_cut_ = parameter("b_cut", "1", spec.b_cut, Range::positive(), "accelerate is cut above this brake command (erad2450.md: 1e-4)");
  c_eps_ = parameter("c_eps", "1", spec.c_eps, Range::positive(), "width of the smooth corners of the command law");
  b_hold_ = parameter("b_hold", "1", spec.b_hold, Range::non_negative(), "brake command held while the target is at rest");
  v_hold_ = parameter("v_hold", "m/s", spec.v_hold_m_s, Range::positive(), "target speed over which the standstill hold fades");
  m_eff_ = parameter("m_eff", "kg", spec.m_eff_kg, Range::non_negative(), "feed-forward effective mass incl. rotating parts");
  m_ = parameter("m", "kg", spec.m_kg, Range::non_negative(), "feed-forward vehicle mass (erad2450.md: 2500 kg)");
  g_ = parameter("g", "m/s2", spec.g_m_s2, Range::positive(), "gravitational acceleration");
  f_R0_ = parameter("f_R0", "1", spec.f_R0, Range::non_negative(), "feed-forward rolling resistance (erad2450.md: 0.007)");
  f_R1_ = parameter("f_R1", "1", spec.f_R1, Range::non_negative(), "feed-forward rolling resistance per v/100 km/h (0.002)");
  c_d_ = parameter("c_d", "1", spec.c_d, Range::non_negative(), "feed-forward drag coefficient (erad2450.md: 0.35)");
  A_ = parameter("A", "m2", spec.A_m2, Range::non_negative(), "feed-forward frontal area (erad2450.md: 2.65 m2)");
  rho_ = parameter("rho_air", "kg/m3", spec.rho_kg_m3, Range::non_negative(), "feed-forward air density (1.18)");
  v_eps_ = parameter("v_eps", "m/s", spec.v_eps_m_s, Range::positive(), "standstill regularisation of the road load");
  F_drive_max_ = parameter("F_drive_max", "N", spec.F_drive_max_N, Range::positive(),
                           "max tractive force T_max i / r (626 * 8.895 / 0.336 = 16 572 N)");
  P_drive_max_ = parameter("P_drive_max", "W", spec.P_drive_max_W, Range::positive(), "max drive power (245 kW)");
  F_brake_max_ = parameter("F_brake_max", "N", spec.F_brake_max_N, Range::positive(), "max brake force (24 525 N)");
  v_ref = signal_input("v_ref", "m/s", 10.0);
  a_ref = signal_input("a_ref", "m/s2", 1.0);
  v = signal_input("v", "m/s", 10.0);
  accelerate = signal_output("accelerate", "1", 0.1);
  brake = signal_output("brake", "1", 0.1);
  x_i = variable("x_i", "1", VarKind::Differential, 0.1, 0.0);
  A = variable("A", "1", VarKind::Differential, 0.1, 0.0);
  B = variable("B", "1", VarKind::Differential, 0.1, 0.0);
  integrator_ = equation("speed error integrator");
  lag_a_ = equation("accelerate lag");
  lag_b_ = equation("brake lag");
}

std::string Driver::type_name() const { return "Driver"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(Driver, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::Driver>("driver");
})
