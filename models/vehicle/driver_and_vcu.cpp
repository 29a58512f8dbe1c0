#include "models/vehicle/driver_and_vcu.h"

#include "components/signal/constant.h"

namespace edrive::vehicle {

namespace {

// The pedals: the driver following the cycle, or both released (coast-down).
void add_pedals(System& scope, const DriverAndVcuSpec& spec, const CycleSignals& cycle, const WheelsAndBrakes& wheels,
                const EMachineSpec& machine, DriverAndVcu& out) {
  if (spec.machine_off) {
    out.accelerate = scope.add<Constant>("accelerate_off", 0.0).y;
    out.brake = scope.add<Constant>("brake_off", 0.0).y;
    return;
  }
  DriverSpec dspec;
  dspec.F_drive_max_N = machine.T_max_N_m * spec.ratio / spec.wheel_radius_m;
  dspec.b_cut = spec.driver_b_cut;
  dspec.T_f_s = spec.driver_T_f_s;
  auto& driver = scope.add<Driver>("driver", dspec);
  scope.connect(cycle.v_ref->y, driver.v_ref);
  scope.connect(cycle.a_ref->y, driver.a_ref);
  scope.connect(wheels.body->v_out, driver.v);
  out.driver = &driver;
  out.accelerate = driver.accelerate;
  out.brake = driver.brake;
}

}  // namespace

DriverAndVcu add_driver_and_vcu(System& scope, const DriverAndVcuSpec& spec, const CycleSignals& cycle, const WheelsAndBrakes& wheels,
                                const Driveline& driveline, const EMachineSpec& machine) {
  DriverAndVcu out;
  VehicleControlUnitSpec vcu_spec;
  vcu_spec.i_total = spec.ratio;
  vcu_spec.r_wheel_m = spec.wheel_radius_m;
  auto& vcu = scope.add<VehicleControlUnit>("vcu", vcu_spec);
  scope.connect(driveline.machine_speed->w, vcu.w_m);
  add_pedals(scope, spec, cycle, wheels, machine, out);
  scope.connect(out.accelerate, vcu.accelerate);
  scope.connect(out.brake, vcu.brake);
  scope.connect(vcu.tau_request, driveline.machine->tau_ref);
  scope.connect(vcu.T_brake_front, wheels.brake[0]->T_cmd);
  scope.connect(vcu.T_brake_front, wheels.brake[1]->T_cmd);
  scope.connect(vcu.T_brake_rear, wheels.brake[2]->T_cmd);
  scope.connect(vcu.T_brake_rear, wheels.brake[3]->T_cmd);
  out.vcu = &vcu;
  return out;
}

}  // namespace edrive::vehicle
