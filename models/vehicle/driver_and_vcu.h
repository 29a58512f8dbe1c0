// The driver and the control unit (docs/vehicle.md "The model"): Driver "driver" (PI + feed-forward on the cycle's
// v_ref, a_ref and the body speed) -> VehicleControlUnit "vcu" (series regeneration) -> machine torque request and
// the four brake commands. Coast-down (machine_off): Constants "accelerate_off", "brake_off" = 0 instead of the
// driver.
#pragma once

#include "components/vehicle/driver.h"
#include "components/vehicle/vehicle_control_unit.h"
#include "lib/model.h"
#include "models/vehicle/cycle_signals.h"
#include "models/vehicle/driveline.h"
#include "models/vehicle/wheels_and_brakes.h"

namespace edrive::vehicle {

struct DriverAndVcuSpec {
  double ratio = 1.0;            // gearbox ratio (the VCU's machine ratio and the driver's drive envelope)
  double wheel_radius_m = 0.336;
  bool machine_off = false;
  double driver_b_cut = 1e-4;    // Driver's accelerate-cut width
  double driver_T_f_s = 0.05;    // Driver's command lag
};

struct DriverAndVcu {
  const VehicleControlUnit* vcu = nullptr;
  const Driver* driver = nullptr;  // nullptr with machine_off
  SignalOutput accelerate, brake;  // the pedal commands the VCU reads
};

DriverAndVcu add_driver_and_vcu(System& scope, const DriverAndVcuSpec& spec, const CycleSignals& cycle, const WheelsAndBrakes& wheels,
                                const Driveline& driveline, const EMachineSpec& machine);

}  // namespace edrive::vehicle
