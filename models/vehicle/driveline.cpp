#include "models/vehicle/driveline.h"

namespace edrive::vehicle {

Driveline add_driveline(System& scope, const DrivelineSpec& spec, const gearbox::GearboxParts& gearbox, const RotaryPort& hub_rl,
                        const RotaryPort& hub_rr, const SignalInput& splash_speed) {
  Driveline out;
  auto& machine = scope.add<EMachine>("machine", spec.machine);
  auto& rotor = scope.add<Inertia>("rotor", spec.rotor_J_kg_m2);
  scope.connect(machine.flange, rotor.flange_a);
  scope.connect(rotor.flange_b, gearbox.input);
  auto& out_torque = scope.add<TorqueSensor>("output_torque");
  scope.connect(gearbox.output, out_torque.flange_a);
  auto& diff = scope.add<OpenDifferential>("differential");
  scope.connect(out_torque.flange_b, diff.carrier);
  auto& shaft_l = scope.add<SideShaft>("side_shaft_l");
  auto& shaft_r = scope.add<SideShaft>("side_shaft_r");
  auto& hub_l = scope.add<PowerSensor>("hub_power_l");
  auto& hub_r = scope.add<PowerSensor>("hub_power_r");
  scope.connect(diff.left, shaft_l.flange_a);
  scope.connect(diff.right, shaft_r.flange_a);
  scope.connect(shaft_l.flange_b, hub_l.flange_a);
  scope.connect(shaft_r.flange_b, hub_r.flange_a);
  scope.connect(hub_l.flange_b, hub_rl);
  scope.connect(hub_r.flange_b, hub_rr);
  auto& w_m = scope.add<SpeedSensor>("machine_speed");
  scope.connect(rotor.flange_a, w_m.flange);
  auto& splash = scope.add<SpeedSensor>("splash_speed");
  scope.connect(gearbox.input, splash.flange);
  scope.connect(splash.w, splash_speed);
  out.machine = &machine;
  out.rotor = &rotor;
  out.output_torque = &out_torque;
  out.side_shaft_l = &shaft_l;
  out.side_shaft_r = &shaft_r;
  out.hub_power_l = &hub_l;
  out.hub_power_r = &hub_r;
  out.machine_speed = &w_m;
  return out;
}

}  // namespace edrive::vehicle
