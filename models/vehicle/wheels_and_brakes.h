// The body on its four wheels with their brakes (docs/vehicle.md "The model"): VehicleBody "body" on the slope
// signal; wheels "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr", all rolling on the body's road port (one kinematic
// cluster with rigid wheels); the rear ones Tyres with slip or RigidWheels, the front ones RigidWheels (braked
// only); a WheelBrake "brake_fl" .. "brake_rr" on every hub.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/vehicle/vehicle_body.h"
#include "components/vehicle/wheel_brake.h"
#include "lib/model.h"

namespace edrive::vehicle {

struct WheelsAndBrakesSpec {
  VehicleBodySpec body;          // with the start speed
  double wheel_radius_m = 0.336;
  double wheel_J_kg_m2 = 1.8;
  bool rear_tyre_slip = true;    // rear Tyres (slip) instead of RigidWheels
  double brake_w_d_rad_s = 0.1;  // WheelBrake damping fade speed
};

// Index 0..3: front left, front right, rear left, rear right.
struct WheelsAndBrakes {
  const VehicleBody* body = nullptr;
  std::array<RotaryPort, 4> hub;
  std::array<const WheelBrake*, 4> brake{};
  std::array<std::string, 4> contact_force;        // full name of each wheel's contact-force unknown [N]
  std::array<double, 4> contact_force_sign{-1, -1, -1, -1};  // propulsive force on the body = sign * force
  std::vector<SignalOutput> slip_power;            // the rear tyres' slip power [W] (none with rigid wheels)
};

WheelsAndBrakes add_wheels_and_brakes(System& scope, const WheelsAndBrakesSpec& spec, const SignalOutput& slope);

}  // namespace edrive::vehicle
