// The vehicle's solver settings (docs/vehicle.md "Solver settings"): the default options, the absolute tolerances
// by unknown (named through the components the vehicle built) and by unit, and the step cap.
#include "models/erad2450/erad2450_vehicle.h"

#include <algorithm>

#include "models/vehicle/handle_names.h"

namespace edrive::erad2450 {

TransientOptions VehicleOptions::default_solver_options() {
  TransientOptions o;
  // Tolerances for a cycle's energy figures, not for its small-scale motion (docs/vehicle.md "Solver settings";
  // the measured trade-off is in docs/performance.md):
  // - rtol 1e-4: the gearbox loss energy agrees with an rtol 1e-6 run to ~1e-4, the battery energy to ~6e-4
  //   (the kinetic work integration error, reported with every run); --rtol 1e-6 for reference runs.
  // - absolute tolerances in each unknown's own unit where atol * nominal would make IDAS resolve motion or
  //   converge bookkeeping that carries no energy (applied by solver_options() to the unknowns the variant has; the
  //   figures and the step logs behind them are in docs/vehicle.md "Solver settings"):
  //   by name (default_absolute_tolerances()): the side shafts' twist (a ~10 Hz mode with almost no damping:
  //   0.03 N m s/rad against a critical ~365) to 1e-4 rad = 1.1 N m of the 11 459 N m/rad shafts; the driver's
  //   states and commands to 1e-3 of full scale (0.6 N m of machine torque, 25 N of brake force; the speed loop
  //   corrects what the command is off); the machine torque lag to 0.313 N m (5e-4 of 626 N m); the brakes'
  //   normalised bristle states to 1e-3; the power sums of the energy meters to 0.1 W;
  //   by unit (default_unit_tolerances()): every power 0.1 W (at most 180 J over the 1800 s WLTC, 1e-5 of its
  //   18 MJ battery discharge, per meter; measured closure 1e-5), force and torque 1e-3 N / N m, speed 1e-5 rad/s
  //   and m/s, current 1e-4 A, acceleration 1e-4 m/s2. With atol 1e-8 x nominal, Newton's convergence test
  //   waited for products like tau w to settle to micro-watts and the error test resolved creep at 1e-8 rad/s
  //   near standstill.
  o.rtol = 1e-4;
  o.atol = 1e-8;
  // The cycle starts with every shaft at rest and all inputs zero: the algebraic torques then grow from zero, and
  // IDAS's error test at t0 fails at h ~ 1e-9 on their start derivatives unless they are left out of it
  // (IDASetSuppressAlg; sound for this index-1 DAE).
  o.suppress_algebraic_error_test = true;
  // The driver -> VCU -> brake chain has switching corners (the brakes' max(T_cmd, 0) at a released pedal, the
  // commands' upper clamp, the regeneration cap) that Newton's iterates can straddle at a pedal change; rarely the
  // accepted algebraic part then drifts off its equations and the corrector fails at every step size (seen about
  // once per two cycles at rtol 1e-4, at brake releases). A restart from the last accepted step with consistent
  // algebraic unknowns recovers; the count is reported (docs/vehicle.md "Solver settings").
  o.max_corrector_restarts = 100;
  return o;
}

std::map<std::string, double> Erad2450Vehicle::default_absolute_tolerances() const {
  using vehicle::unknown_name;
  std::map<std::string, double> a;
  for (const SideShaft* shaft : {driveline_.side_shaft_l, driveline_.side_shaft_r}) a[unknown_name(*shaft, shaft->phi)] = 1e-4;
  if (driver_) {
    for (const VarRef state : {driver_->A, driver_->B, driver_->x_i}) a[unknown_name(*driver_, state)] = 1e-3;
    for (const SignalOutput& command : {driver_->accelerate, driver_->brake}) a[unknown_name(command)] = 1e-3;
  }
  a[unknown_name(*driveline_.machine, driveline_.machine->tau_lag)] = 0.313;
  for (const WheelBrake* brake : wheels_.brake) a[unknown_name(*brake, brake->z)] = 1e-3;
  // The meters' power sums (Sum blocks: their outputs carry no unit).
  for (const std::string& p : names_.meters.power_sums) a[p] = 0.1;
  return a;
}

std::map<std::string, double> VehicleOptions::default_unit_tolerances() {
  return {{"W", 0.1}, {"N", 1e-3}, {"N.m", 1e-3}, {"rad/s", 1e-5}, {"m/s", 1e-5}, {"A", 1e-4}, {"m/s2", 1e-4}};
}

TransientOptions Erad2450Vehicle::solver_options() const {
  TransientOptions o = options_.solver;
  const auto& us = model_.unknowns();
  if (options_.apply_default_absolute_tolerances) {
    for (const auto& [name, tol] : default_absolute_tolerances())
      if (!o.absolute_tolerances.count(name) && std::any_of(us.begin(), us.end(), [&](const auto& u) { return u.name == name; }))
        o.absolute_tolerances[name] = tol;
    for (const auto& [unit, tol] : VehicleOptions::default_unit_tolerances()) o.unit_absolute_tolerances.emplace(unit, tol);
  }
  // IDAS must not step over a feature of the trace: at standstill its steps grew to 24 s, and one stepped over a
  // whole 18 s micro-trip (WLTC 512-530 s) that starts and ends at rest, so the car never drove it. The step is
  // capped at the trace's shortest sample interval (1 s for WLTC and NEDC) unless solver.max_step is set.
  if (!(o.max_step > 0.0)) o.max_step = cycle_.min_sample_interval_s();
  return o;
}

}  // namespace edrive::erad2450
