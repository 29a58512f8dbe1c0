#include "components/vehicle/wheel_brake.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

WheelBrake::WheelBrake(const ComponentContext& ctx, const WheelBrakeSpec& spec) : Element(ctx) {
  phi_c_ = parameter("phi_c", "rad", spec.phi_c_rad, Range::positive(), "bristle angle (Dahl model)");
  t_d_ = parameter("t_d", "s", spec.t_d_s, Range::non_negative(), "bristle damping time (LuGre sigma_1 / sigma_0)");
  w_d_ = parameter("w_d", "rad/s", spec.w_d_rad_s, Range::positive(), "the bristle damping fades out above ~w_d");
  flange = rotary_port("flange");
  T_cmd = signal_input("T_cmd", "N.m", 1000.0);
  tau = signal_output("tau", "N.m", 1000.0);
  P_loss = signal_output("P_loss", "W", 1000.0);
  heat_port = optional_heat_port("heat_port", 298.15);
  z = variable("z", "1", VarKind::Differential, 1.0, spec.z_start);
  bristle_ = equation("bristle state");
}

std::string WheelBrake::type_name() const { return "WheelBrake"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(WheelBrake, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::WheelBrake>("brake");
})
