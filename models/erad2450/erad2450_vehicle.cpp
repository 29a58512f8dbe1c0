#include "models/erad2450/erad2450_vehicle.h"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/units.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/thermal/loss_table.h"
#include "models/vehicle/handle_names.h"
#include "models/vehicle/kinetic_work_meters.h"

namespace edrive::erad2450 {

namespace {
constexpr double kKmh = 1.0 / 3.6;  // km/h -> m/s
}  // namespace

Table3D generate_vehicle_loss_table(const gearbox::GearboxSpec& spec) {
  gearbox::GearboxBench bench(spec);
  return thermal::generate_loss_table(bench, thermal::default_loss_table_grid());
}

Erad2450Vehicle::Erad2450Vehicle(const gearbox::GearboxSpec& spec, const vehicle::DriveCycle& cycle, const VehicleOptions& options)
    : model_("vehicle"), spec_(spec), cycle_(cycle), options_(options) {
  validate_inputs();
  T_start_K_ = units::celsius_to_kelvin(options_.start_temp_C);
  v_start_m_s_ = (options_.v_start_kmh ? *options_.v_start_kmh : cycle_.speed_kmh.front()) * kKmh;
  if (options_.gearbox == GearboxVariant::Map && !options_.loss_table) options_.loss_table = generate_vehicle_loss_table(spec_);
  build();
  model_.assemble();
  for (const auto& [name, value] : options_.parameters) model_.parameters().set(name, value);
  stored_ = vehicle::StoredEnergy(model_, {driveline_.side_shaft_l, driveline_.side_shaft_r});
}

void Erad2450Vehicle::validate_inputs() const {
  vehicle::validate_drive_cycle(cycle_, cycle_.source.empty() ? "driving cycle" : cycle_.source);
  if (!spec_.thermal)
    throw InputError(fmt::format("{}: the gearbox data file has no \"thermal\" section (the vehicle model needs it)", spec_.source));
  if (spec_.lubricants.find(spec_.oil) == spec_.lubricants.end())
    throw InputError(fmt::format("{}: unknown gearbox oil '{}'", spec_.source, spec_.oil));
  if (!(options_.output_interval_s > 0.0)) throw InputError("vehicle: output interval must be > 0");
}

// The parts in the order the unknowns are numbered by (a different order changes the solver's rounding).
void Erad2450Vehicle::build() {
  auto& m = model_;
  const double r_w = options_.wheel_radius_m;
  gearbox_ = vehicle::add_vehicle_gearbox(m, spec_, spec_.lubricants.at(spec_.oil), options_.gearbox,
                                          options_.loss_table ? &*options_.loss_table : nullptr, T_start_K_,
                                          units::celsius_to_kelvin(options_.ambient_C));
  const vehicle::CycleSignals signals = vehicle::add_cycle_signals(m, cycle_);
  vehicle::WheelsAndBrakesSpec wheels;
  wheels.body = options_.body;
  wheels.body.v_start_m_s = v_start_m_s_;
  wheels.wheel_radius_m = r_w;
  wheels.wheel_J_kg_m2 = options_.wheel_J_kg_m2;
  wheels.rear_tyre_slip = options_.rear_tyre_slip;
  wheels.brake_w_d_rad_s = options_.brake_w_d_rad_s;
  wheels_ = vehicle::add_wheels_and_brakes(m, wheels, signals.slope->y);
  vehicle::DrivelineSpec drive;
  drive.rotor_J_kg_m2 = options_.rotor_J_kg_m2;
  driveline_ = vehicle::add_driveline(m, drive, gearbox_.parts, wheels_.hub[2], wheels_.hub[3], gearbox_.nodes.splash_speed);
  // The VCU and the driver's drive envelope use the gearbox's own ratio.
  const vehicle::DriverAndVcuSpec control{gearbox_.parts.ratio, r_w, options_.machine_off, options_.driver_b_cut, options_.driver_T_f_s};
  const vehicle::DriverAndVcu controls = vehicle::add_driver_and_vcu(m, control, signals, wheels_, driveline_, drive.machine);
  driver_ = controls.driver;
  auto& battery = m.add<Battery>("battery");
  m.connect(driveline_.machine->P_el, battery.P_el);
  names_.meters = vehicle::add_balance_meters(m, gearbox_, wheels_, driveline_, battery);
  collect_names(signals, controls);
}

void Erad2450Vehicle::collect_names(const vehicle::CycleSignals& signals, const vehicle::DriverAndVcu& controls) {
  using vehicle::unknown_name;
  const VehicleBody& body = *wheels_.body;
  names_.v = unknown_name(body.v_out);
  names_.v_ref = unknown_name(signals.v_ref->y);
  names_.a_ref = unknown_name(signals.a_ref->y);
  names_.slope = unknown_name(signals.slope->y);
  names_.out_torque = unknown_name(driveline_.output_torque->tau);
  names_.machine_tau = unknown_name(driveline_.machine->tau);
  names_.machine_P_el = unknown_name(driveline_.machine->P_el);
  names_.T_regen = unknown_name(controls.vcu->T_regen);
  names_.T_demand = unknown_name(controls.vcu->T_demand);
  names_.accelerate = unknown_name(controls.accelerate);
  names_.brake = unknown_name(controls.brake);
  names_.F_roll = unknown_name(body.F_roll);
  names_.F_aero = unknown_name(body.F_aero);
  names_.F_slope = unknown_name(body.F_slope);
  names_.hub_power_l = unknown_name(driveline_.hub_power_l->power);
  names_.hub_power_r = unknown_name(driveline_.hub_power_r->power);
  for (std::size_t k = 0; k < 4; ++k) {
    names_.wheel_F[k] = wheels_.contact_force[k];
    names_.wheel_F_sign[k] = wheels_.contact_force_sign[k];
  }
  names_.heat_to_ambient = gearbox_.nodes.ambient_heat_unknown;
  names_.machine_speed = vehicle::across_name(driveline_.rotor->flange_a);
  names_.output_speed = vehicle::across_name(gearbox_.parts.output);
}

void Erad2450Vehicle::set_rolling_speeds(std::vector<double>& y, double v) const {
  // The body at v, the gearbox output and the differential's sides at the wheel speed (they roll with the
  // wheels), the rear hubs too; the machine follows the output through the gearbox's cluster.
  const double w_wheel = v / options_.wheel_radius_m;
  auto set = [&](const detail::PortHandle& port, double value) {
    const auto [col, f] = model_.across(vehicle::across_name(port));
    y[static_cast<std::size_t>(col)] = value / f;
  };
  set(wheels_.body->road, v);
  set(gearbox_.parts.output, w_wheel);
  set(driveline_.side_shaft_l->flange_a, w_wheel);
  set(driveline_.side_shaft_r->flange_a, w_wheel);
  set(wheels_.hub[2], w_wheel);
  set(wheels_.hub[3], w_wheel);
}

std::vector<double> Erad2450Vehicle::initial_state() const {
  std::vector<double> y0 = model_.start_values();
  for (int i = 0; i < model_.size(); ++i)
    if (model_.unknowns()[static_cast<std::size_t>(i)].unit == "K") y0[static_cast<std::size_t>(i)] = T_start_K_;
  set_rolling_speeds(y0, v_start_m_s_);
  return y0;
}

std::vector<double> Erad2450Vehicle::output_times() const {
  const double t0 = cycle_.time_s.front();
  const double t1 = options_.stop_s ? std::min(*options_.stop_s, cycle_.time_s.back()) : cycle_.time_s.back();
  auto g = TransientSolver::grid(t0, t1, options_.output_interval_s);
  if (!g.empty() && g.front() <= t0) g.erase(g.begin());
  if (!g.empty() && g.back() < t1 - 1e-9) g.push_back(t1);
  return g;
}

double Erad2450Vehicle::effective_mass_kg() const {
  // Every speed of a rolling vehicle at 1 m/s: 2 E_kin / v^2 = m + sum J (w / v)^2.
  std::vector<double> y(static_cast<std::size_t>(model_.size()), 0.0);
  set_rolling_speeds(y, 1.0);
  return 2.0 * kinetic_energy_J(y.data());
}

Result Erad2450Vehicle::run() {
  // The solver runs in a fresh workspace: the modes (brakes, driver) start at their initial values on every run.
  // The kinetic work meters carry copies of the inertias and masses: take the current values (after --set).
  vehicle::copy_inertias_into_meters(model_.parameters(), names_.meters.kinetic);
  TransientSolver solver(model_, solver_options());
  const std::vector<double> y0 = initial_state();
  return solver.simulate(cycle_.time_s.front(), output_times(), y0, std::vector<double>(y0.size(), 0.0));
}

CycleResult Erad2450Vehicle::simulate() {
  const auto t_wall = std::chrono::steady_clock::now();
  CycleResult out;
  out.cycle = cycle_.name;
  out.gearbox = options_.gearbox;
  out.unknowns = model_.size();
  out.raw = run();
  out.stats = out.raw.stats;
  out.time_s = out.raw.times();
  out.duration_s = out.time_s.back() - out.time_s.front();
  add_signal_traces(out);
  add_temperature_and_loss_traces(out);
  add_tracking_and_means(out);
  add_energy_balance(out);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return out;
}

}  // namespace edrive::erad2450
