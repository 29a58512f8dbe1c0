#include "components/vehicle/vehicle_control_unit.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

VehicleControlUnit::VehicleControlUnit(const ComponentContext& ctx, const VehicleControlUnitSpec& spec)
    : Element(ctx) {
  T_max_ = parameter("T_max", "N.m", spec.T_max_N_m, Range::positive(), "machine max motoring torque (erad2450.md: 626 N m)");
  P_max_ = parameter("P_max", "W", spec.P_max_W, Range::positive(), "machine max motoring power (erad2450.md: 245 kW)");
  T_max_gen_ = parameter("T_max_gen", "N.m", spec.T_max_gen_N_m, Range::positive(), "machine max generating torque");
  P_regen_max_ = parameter("P_regen_max", "W", spec.P_regen_max_W, Range::positive(),
                           "regeneration power limit (erad2450.md: 245 kW)");
  i_ = parameter("i_total", "1", spec.i_total, Range::positive(), "machine-to-wheel ratio (erad2450.md: 8.895)");
  r_wheel_ = parameter("r_wheel", "m", spec.r_wheel_m, Range::positive(), "wheel radius (erad2450.md: 0.336 m)");
  F_brake_max_ = parameter("F_brake_max", "N", spec.F_brake_max_N, Range::non_negative(),
                           "max brake force m g mu (erad2450.md: 24 525 N)");
  front_share_ = parameter("front_share", "1", spec.front_share, Range::closed(0.0, 1.0),
                           "front-axle share of the brake demand (erad2450.md: 0.7)");
  v_fade_ = parameter("v_regen_fade", "m/s", spec.v_regen_fade_m_s, Range::positive(),
                      "regeneration fades with tanh(v / v_regen_fade) towards standstill");
  accelerate = signal_input("accelerate", "1", 0.1);
  brake = signal_input("brake", "1", 0.1);
  w_m = signal_input("w_m", "rad/s", 100.0);
  tau_request = signal_output("tau_request", "N.m", 100.0);
  T_brake_front = signal_output("T_brake_front", "N.m", 100.0);
  T_brake_rear = signal_output("T_brake_rear", "N.m", 100.0);
  T_demand = signal_output("T_demand", "N.m", 100.0);
  T_regen = signal_output("T_regen", "N.m", 100.0);
}

std::string VehicleControlUnit::type_name() const { return "VehicleControlUnit"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(VehicleControlUnit, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::VehicleControlUnit>("vcu");
})
