// The drive line from the machine to the rear hubs (docs/vehicle.md "The model"):
//   EMachine "machine" -> Inertia "rotor" -> gearbox -> TorqueSensor "output_torque" -> OpenDifferential
//   "differential" -> SideShaft "side_shaft_l/r" -> PowerSensor "hub_power_l/r" -> rear hubs;
//   SpeedSensor "machine_speed" on the rotor, "splash_speed" on the gearbox input (the thermal network's splash speed).
#pragma once

#include "components/rotary/inertia.h"
#include "components/rotary/power_sensor.h"
#include "components/rotary/speed_sensor.h"
#include "components/rotary/torque_sensor.h"
#include "components/vehicle/e_machine.h"
#include "components/vehicle/open_differential.h"
#include "components/vehicle/side_shaft.h"
#include "lib/model.h"
#include "models/gearbox/gearbox_builder.h"

namespace edrive::vehicle {

struct DrivelineSpec {
  EMachineSpec machine;
  double rotor_J_kg_m2 = 0.072;  // erad2450.md
};

struct Driveline {
  const EMachine* machine = nullptr;
  const Inertia* rotor = nullptr;
  const TorqueSensor* output_torque = nullptr;
  const SideShaft* side_shaft_l = nullptr;
  const SideShaft* side_shaft_r = nullptr;
  const PowerSensor* hub_power_l = nullptr;
  const PowerSensor* hub_power_r = nullptr;
  const SpeedSensor* machine_speed = nullptr;
};

Driveline add_driveline(System& scope, const DrivelineSpec& spec, const gearbox::GearboxParts& gearbox, const RotaryPort& hub_rl,
                        const RotaryPort& hub_rr, const SignalInput& splash_speed);

}  // namespace edrive::vehicle
