// The energy meters of the vehicle's balance (docs/vehicle.md "Energy balance"), every term an integrator state:
//   Integrator "e_gearbox_loss", "e_road_loss", "e_machine_loss", "e_battery_loss", "e_brake_front/rear" (of the
//   Sum of the two brakes' powers), "e_side_shaft_damping", "distance", "e_tyre_slip" (with tyres);
//   ProductIntegrator "e_slope" (F_slope v); SignSplitIntegrator "e_battery_split" (discharge / regeneration) and
//   "e_wheel_split" (work at the rear hubs: drive / return); the kinetic work meters (kinetic_work_meters.h).
#pragma once

#include <string>
#include <vector>

#include "components/vehicle/battery.h"
#include "lib/model.h"
#include "models/vehicle/driveline.h"
#include "models/vehicle/kinetic_work_meters.h"
#include "models/vehicle/vehicle_gearbox.h"
#include "models/vehicle/wheels_and_brakes.h"

namespace edrive::vehicle {

// Full names of the meters' states (empty: the meter is absent, e.g. tyre_slip with rigid wheels).
struct BalanceMeters {
  std::string battery, battery_loss, machine_loss, gearbox_loss, side_shaft_damping, brake_front, brake_rear, road_loss,
      slope, discharge, regen, wheel_drive, wheel_brake, distance, tyre_slip;
  std::vector<KineticMeter> kinetic;
  std::vector<std::string> power_sums;  // the Sum blocks' outputs the meters integrate
};

BalanceMeters add_balance_meters(Model& model, const VehicleGearbox& gearbox, const WheelsAndBrakes& wheels,
                                 const Driveline& driveline, const Battery& battery);

}  // namespace edrive::vehicle
