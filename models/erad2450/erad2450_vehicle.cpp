#include "models/erad2450/erad2450_vehicle.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "components/rotary/inertia.h"
#include "components/rotary/power_sensor.h"
#include "components/rotary/speed_sensor.h"
#include "components/rotary/torque_sensor.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "components/signal/sum.h"
#include "components/signal/time_table.h"
#include "components/thermal/heat_flow_sensor.h"
#include "components/vehicle/battery.h"
#include "components/vehicle/driver.h"
#include "components/vehicle/e_machine.h"
#include "components/vehicle/open_differential.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/side_shaft.h"
#include "components/vehicle/tyre.h"
#include "components/vehicle/vehicle_body.h"
#include "components/vehicle/vehicle_control_unit.h"
#include "components/vehicle/wheel_brake.h"
#include "lib/error.h"
#include "lib/units.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/thermal/loss_table.h"
#include "models/vehicle/energy_meters.h"

namespace edrive::erad2450 {

namespace {
constexpr double kKmh = 1.0 / 3.6;  // km/h -> m/s

std::string port_w(const detail::PortHandle& p) { return p.owner->name() + "." + p.owner->port(p.index).name + ".w"; }

double trapezoid(const std::vector<double>& t, const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) s += 0.5 * (x[k] + x[k - 1]) * (t[k] - t[k - 1]);
  return s;
}
// A body that stores kinetic energy: an Inertia, a wheel (RigidWheel or Tyre) or the VehicleBody, with its speed
// port, the across name of that speed and the name of its inertia J [kg m2] or mass m [kg]. One list for the
// kinetic work meters and for kinetic_energy_J(), so the two cannot disagree on which bodies count.
struct InertialBody {
  const Component* component = nullptr;
  const RotaryPort* flange = nullptr;       // rotating bodies
  const TranslationalPort* road = nullptr;  // the vehicle body
  std::string speed, inertia;
};

std::vector<InertialBody> inertial_bodies(const Model& m) {
  std::vector<InertialBody> out;
  for (const auto& c : m.components()) {
    const std::string& n = c->name();
    if (const auto* in = dynamic_cast<const Inertia*>(c.get()))
      out.push_back({in, &in->flange_a, nullptr, n + ".flange_a.w", n + ".J"});
    else if (const auto* w = dynamic_cast<const RigidWheel*>(c.get()))
      out.push_back({w, &w->hub, nullptr, n + ".hub.w", n + ".J"});
    else if (const auto* t = dynamic_cast<const Tyre*>(c.get()))
      out.push_back({t, &t->hub, nullptr, n + ".hub.w", n + ".J"});
    else if (const auto* b = dynamic_cast<const VehicleBody*>(c.get()))
      out.push_back({b, nullptr, &b->road, n + ".road.v", n + ".m"});
  }
  return out;
}

}  // namespace

TransientOptions VehicleOptions::default_solver_options() {
  TransientOptions o;
  // Tolerances for a cycle's energy figures, not for its small-scale motion (docs/vehicle.md "Solver settings";
  // the measured trade-off is in docs/performance.md):
  // - rtol 1e-4: the gearbox loss energy agrees with an rtol 1e-6 run to ~1e-4, the battery energy to ~6e-4
  //   (the kinetic work integration error, reported with every run); --rtol 1e-6 for reference runs.
  // - absolute tolerances in each unknown's own unit where atol * nominal would make IDAS resolve motion or
  //   converge bookkeeping that carries no energy (applied in simulate() to the unknowns the variant has; the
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

std::map<std::string, double> VehicleOptions::default_absolute_tolerances() {
  std::map<std::string, double> a;
  for (const char* shaft : {"vehicle.side_shaft_l.phi", "vehicle.side_shaft_r.phi"}) a[shaft] = 1e-4;
  for (const char* d : {"vehicle.driver.A", "vehicle.driver.B", "vehicle.driver.x_i", "vehicle.driver.accelerate", "vehicle.driver.brake"})
    a[d] = 1e-3;
  a["vehicle.machine.tau_lag"] = 0.313;
  for (const char* b : {"vehicle.brake_fl.z", "vehicle.brake_fr.z", "vehicle.brake_rl.z", "vehicle.brake_rr.z"}) a[b] = 1e-3;
  // The meters' power sums (Sum blocks: their outputs carry no unit).
  for (const char* p : {"vehicle.brake_front_power.y", "vehicle.brake_rear_power.y", "vehicle.side_shaft_damping.y", "vehicle.hub_power.y",
                        "vehicle.tyre_slip_power.y"})
    a[p] = 0.1;
  return a;
}

std::map<std::string, double> VehicleOptions::default_unit_tolerances() {
  return {{"W", 0.1}, {"N", 1e-3}, {"N.m", 1e-3}, {"rad/s", 1e-5}, {"m/s", 1e-5}, {"A", 1e-4}, {"m/s2", 1e-4}};
}

double EnergyTerms::sum_of_terms_J() const {
  return battery_loss_J + machine_loss_J + gearbox_loss_J + side_shaft_damping_J + brake_front_J + brake_rear_J + road_loss_J +
         tyre_slip_J + slope_J + kinetic_change_J + spring_change_J;
}

const std::vector<double>& CycleResult::trace(const std::string& name) const {
  for (const auto& [n, v] : series)
    if (n == name) return v;
  throw InputError(fmt::format("cycle result has no trace '{}'", name));
}

Table3D generate_vehicle_loss_table(const gearbox::GearboxSpec& spec) {
  gearbox::GearboxBench bench(spec);
  return thermal::generate_loss_table(bench, thermal::default_loss_table_grid());
}

Erad2450Vehicle::Erad2450Vehicle(const gearbox::GearboxSpec& spec, const vehicle::DriveCycle& cycle, const VehicleOptions& options)
    : model_("vehicle"), spec_(spec), cycle_(cycle), options_(options) {
  vehicle::validate_drive_cycle(cycle_, cycle_.source.empty() ? "driving cycle" : cycle_.source);
  if (!spec_.thermal)
    throw InputError(fmt::format("{}: the gearbox data file has no \"thermal\" section (the vehicle model needs it)", spec_.source));
  const auto oil_it = spec_.lubricants.find(spec_.oil);
  if (oil_it == spec_.lubricants.end()) throw InputError(fmt::format("{}: unknown gearbox oil '{}'", spec_.source, spec_.oil));
  if (options_.gearbox != "physical" && options_.gearbox != "map")
    throw InputError(fmt::format("vehicle gearbox '{}' is not one of physical, map", options_.gearbox));
  if (!(options_.output_interval_s > 0.0)) throw InputError("vehicle: output interval must be > 0");
  T_start_K_ = units::celsius_to_kelvin(options_.start_temp_C);
  v_start_m_s_ = (options_.v_start_kmh ? *options_.v_start_kmh : cycle_.speed_kmh.front()) * kKmh;
  const double r_w = options_.wheel_radius_m;
  auto& m = model_;

  // Gearbox (physical or map-based) and its thermal network.
  auto& gb = m.add_subsystem("gearbox");
  if (options_.gearbox == "physical") {
    parts_ = gearbox::build_gearbox(gb, spec_);
  } else {
    if (!options_.loss_table) options_.loss_table = generate_vehicle_loss_table(spec_);
    parts_ = thermal::build_map_gearbox(gb, spec_.overall_ratio(), *options_.loss_table);
  }
  if (!parts_.oil.valid()) throw ModelError("vehicle: the gearbox has no loss component with a heat port");
  auto& th = m.add_subsystem("thermal");
  nodes_ = thermal::build_thermal_network(th, *spec_.thermal, oil_it->second, T_start_K_);
  auto& ambient = m.add<Constant>("ambient", units::celsius_to_kelvin(options_.ambient_C), "K");
  m.connect(ambient.y, nodes_.ambient_temperature);
  auto& loss_heat = m.add<HeatFlowSensor>("gearbox_loss_heat");
  m.connect(parts_.oil, loss_heat.port_a);
  m.connect(loss_heat.port_b, nodes_.loss_node);

  // Cycle inputs.
  const auto v_ref = cycle_.speed_m_s();
  const auto a_ref = cycle_.acceleration_m_s2();
  // C1 cubic Hermite interpolation (slopes = the central differences, i.e. the a_ref samples): with linear
  // interpolation of the 1 Hz samples v_ref has a kink and a_ref a slope jump every second, each of which
  // kicks the drive line's ~10 Hz torsional mode and restarts IDAS at low order. The Hermite integral over the
  // cycle equals the trapezoid distance up to end terms; the spline may dip < 0.1 m/s below 0 before a start.
  auto& v_table = m.add<TimeTable>("v_ref", cycle_.time_s, v_ref, "m/s", Interpolation::CubicHermite);
  auto& a_table = m.add<TimeTable>("a_ref", cycle_.time_s, a_ref, "m/s2", Interpolation::CubicHermite);
  const std::vector<double> slope = cycle_.has_slope() ? cycle_.slope_pct : std::vector<double>(cycle_.time_s.size(), 0.0);
  auto& s_table = m.add<TimeTable>("slope", cycle_.time_s, slope, "1");

  // Vehicle body and wheels (all four wheels roll with the body: one kinematic cluster).
  VehicleBodySpec body_spec = options_.body;
  body_spec.v_start_m_s = v_start_m_s_;
  auto& body = m.add<VehicleBody>("body", body_spec);
  m.connect(s_table.y, body.slope);
  const char* wheel_names[4] = {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};
  RotaryPort hub[4];
  WheelBrake* brake[4];
  std::vector<const SignalOutput*> slip_power;
  for (int k = 0; k < 4; ++k) {
    if (k >= 2 && options_.rear_tyre_slip) {
      TyreSpec ts;
      ts.r_m = r_w;
      ts.J_kg_m2 = options_.wheel_J_kg_m2;
      ts.w_start_rad_s = v_start_m_s_ / r_w;
      auto& tyre = m.add<Tyre>(wheel_names[k], ts);
      m.connect(tyre.road, body.road);
      hub[k] = tyre.hub;
      slip_power.push_back(&tyre.P_loss);
      names_.wheel_F[k] = tyre.name() + ".F_x";
      names_.wheel_F_sign[k] = 1.0;
    } else {
      auto& wheel = m.add<RigidWheel>(wheel_names[k], r_w, options_.wheel_J_kg_m2);
      m.connect(wheel.road, body.road);
      hub[k] = wheel.hub;
      names_.wheel_F[k] = wheel.name() + ".F";
    }
    WheelBrakeSpec bs;
    bs.w_d_rad_s = options_.brake_w_d_rad_s;
    brake[k] = &m.add<WheelBrake>(fmt::format("brake_{}", std::string(wheel_names[k]).substr(6)), bs);
    m.connect(brake[k]->flange, hub[k]);
  }

  // Drive line: machine -> rotor -> gearbox -> output torque sensor -> differential -> side shafts -> hubs.
  EMachineSpec em_spec;
  auto& machine = m.add<EMachine>("machine", em_spec);
  auto& rotor = m.add<Inertia>("rotor", options_.rotor_J_kg_m2);
  m.connect(machine.flange, rotor.flange_a);
  m.connect(rotor.flange_b, parts_.input);
  auto& out_torque = m.add<TorqueSensor>("output_torque");
  m.connect(parts_.output, out_torque.flange_a);
  auto& diff = m.add<OpenDifferential>("differential");
  m.connect(out_torque.flange_b, diff.carrier);
  auto& shaft_l = m.add<SideShaft>("side_shaft_l");
  auto& shaft_r = m.add<SideShaft>("side_shaft_r");
  auto& hub_l = m.add<PowerSensor>("hub_power_l");
  auto& hub_r = m.add<PowerSensor>("hub_power_r");
  m.connect(diff.left, shaft_l.flange_a);
  m.connect(diff.right, shaft_r.flange_a);
  m.connect(shaft_l.flange_b, hub_l.flange_a);
  m.connect(shaft_r.flange_b, hub_r.flange_a);
  m.connect(hub_l.flange_b, hub[2]);
  m.connect(hub_r.flange_b, hub[3]);
  auto& w_m = m.add<SpeedSensor>("machine_speed");
  m.connect(rotor.flange_a, w_m.flange);
  auto& splash = m.add<SpeedSensor>("splash_speed");
  m.connect(parts_.input, splash.flange);
  m.connect(splash.w, nodes_.splash_speed);

  // Driver and control unit (series regeneration); machine ratio = the gearbox's.
  VehicleControlUnitSpec vcu_spec;
  vcu_spec.i_total = parts_.ratio;
  vcu_spec.r_wheel_m = r_w;
  auto& vcu = m.add<VehicleControlUnit>("vcu", vcu_spec);
  m.connect(w_m.w, vcu.w_m);
  if (options_.machine_off) {
    auto& zero_a = m.add<Constant>("accelerate_off", 0.0);
    auto& zero_b = m.add<Constant>("brake_off", 0.0);
    m.connect(zero_a.y, vcu.accelerate);
    m.connect(zero_b.y, vcu.brake);
    names_.accelerate = zero_a.name() + ".y";
    names_.brake = zero_b.name() + ".y";
  } else {
    DriverSpec dspec;
    dspec.F_drive_max_N = em_spec.T_max_N_m * parts_.ratio / r_w;
    dspec.b_cut = options_.driver_b_cut;
    dspec.T_f_s = options_.driver_T_f_s;
    auto& driver = m.add<Driver>("driver", dspec);
    m.connect(v_table.y, driver.v_ref);
    m.connect(a_table.y, driver.a_ref);
    m.connect(body.v_out, driver.v);
    m.connect(driver.accelerate, vcu.accelerate);
    m.connect(driver.brake, vcu.brake);
    names_.accelerate = driver.name() + ".accelerate";
    names_.brake = driver.name() + ".brake";
  }
  m.connect(vcu.tau_request, machine.tau_ref);
  m.connect(vcu.T_brake_front, brake[0]->T_cmd);
  m.connect(vcu.T_brake_front, brake[1]->T_cmd);
  m.connect(vcu.T_brake_rear, brake[2]->T_cmd);
  m.connect(vcu.T_brake_rear, brake[3]->T_cmd);
  auto& battery = m.add<Battery>("battery");
  m.connect(machine.P_el, battery.P_el);

  // Energy meters (integrator states).
  auto integrate = [&](const std::string& name, const SignalOutput& u) -> std::string {
    auto& I = m.add<Integrator>(name, 1.0, 0.0, 1e5);
    m.connect(u, I.u);
    return I.name() + ".y";
  };
  names_.e_gearbox = integrate("e_gearbox_loss", loss_heat.Q_flow);
  names_.e_road = integrate("e_road_loss", body.P_loss);
  names_.e_machine = integrate("e_machine_loss", machine.P_loss);
  names_.e_batt_loss = integrate("e_battery_loss", battery.P_loss);
  auto& brake_front = m.add<Sum>("brake_front_power");
  m.connect(brake[0]->P_loss, brake_front.u1);
  m.connect(brake[1]->P_loss, brake_front.u2);
  auto& brake_rear = m.add<Sum>("brake_rear_power");
  m.connect(brake[2]->P_loss, brake_rear.u1);
  m.connect(brake[3]->P_loss, brake_rear.u2);
  names_.e_brake_front = integrate("e_brake_front", brake_front.y);
  names_.e_brake_rear = integrate("e_brake_rear", brake_rear.y);
  auto& shaft_loss = m.add<Sum>("side_shaft_damping");
  m.connect(shaft_l.P_loss, shaft_loss.u1);
  m.connect(shaft_r.P_loss, shaft_loss.u2);
  names_.e_shaft = integrate("e_side_shaft_damping", shaft_loss.y);
  names_.distance = integrate("distance", body.v_out);
  auto& slope_work = m.add<vehicle::ProductIntegrator>("e_slope");
  m.connect(body.F_slope, slope_work.u1);
  m.connect(body.v_out, slope_work.u2);
  names_.e_slope = slope_work.name() + ".y";
  auto& batt_split = m.add<vehicle::SignSplitIntegrator>("e_battery_split");
  m.connect(machine.P_el, batt_split.u);
  names_.e_discharge = batt_split.name() + ".pos";
  names_.e_regen = batt_split.name() + ".neg";
  auto& hub_power = m.add<Sum>("hub_power");
  m.connect(hub_l.power, hub_power.u1);
  m.connect(hub_r.power, hub_power.u2);
  auto& wheel_split = m.add<vehicle::SignSplitIntegrator>("e_wheel_split");
  m.connect(hub_power.y, wheel_split.u);
  names_.e_wheel_drive = wheel_split.name() + ".pos";
  names_.e_wheel_brake = wheel_split.name() + ".neg";
  names_.e_battery = battery.name() + ".E";
  // Kinetic work of every inertia, body and wheel (the bodies kinetic_energy_J() sums).
  for (const InertialBody& ib : inertial_bodies(m)) {
    using Motion = vehicle::KineticWorkMeter::Motion;
    std::string local = ib.component->name().substr(ib.component->name().find('.') + 1);  // without the model's name
    std::replace(local.begin(), local.end(), '.', '_');
    const double inertia = m.parameters().value(ib.inertia);
    auto& k = m.add<vehicle::KineticWorkMeter>("e_kinetic_" + local, ib.flange ? Motion::Rotary : Motion::Translational, inertia);
    if (ib.flange)
      m.connect(k.flange, *ib.flange);
    else
      m.connect(k.road, *ib.road);
    names_.e_kinetic.push_back({ib.inertia, k.name() + (ib.flange ? ".J" : ".m"), k.name() + ".E"});
  }
  if (!slip_power.empty()) {
    auto& slip = m.add<Sum>("tyre_slip_power");
    m.connect(*slip_power[0], slip.u1);
    m.connect(*slip_power[1], slip.u2);
    names_.e_slip = integrate("e_tyre_slip", slip.y);
  }

  names_.v = body.name() + ".v";
  names_.v_ref = v_table.name() + ".y";
  names_.a_ref = a_table.name() + ".y";
  names_.slope = s_table.name() + ".y";
  names_.out_torque = out_torque.name() + ".tau";
  names_.machine_tau = machine.name() + ".tau";
  names_.machine_P_el = machine.name() + ".P_el";
  names_.T_regen = vcu.name() + ".T_regen";
  names_.T_demand = vcu.name() + ".T_demand";
  names_.F_roll = body.name() + ".F_roll";
  names_.F_aero = body.name() + ".F_aero";
  names_.F_slope = body.name() + ".F_slope";
  names_.hub_power_l = hub_l.name() + ".power";
  names_.hub_power_r = hub_r.name() + ".power";
  names_.heat_to_ambient = nodes_.ambient_heat_unknown;
  names_.machine_speed = port_w(rotor.flange_a);
  names_.output_speed = port_w(parts_.output);
  m.assemble();
  for (const auto& [name, value] : options_.parameters) m.parameters().set(name, value);
  collect_stored_energy_terms();
}

std::vector<double> Erad2450Vehicle::initial_state() const {
  std::vector<double> y0 = model_.start_values();
  for (int i = 0; i < model_.size(); ++i)
    if (model_.unknowns()[static_cast<std::size_t>(i)].unit == "K") y0[static_cast<std::size_t>(i)] = T_start_K_;
  // Every speed consistent with the start speed: body, wheels (cluster), gearbox output = wheel speed (the
  // differential's sides roll with the wheels), machine = ratio x output.
  const double w_wheel = v_start_m_s_ / options_.wheel_radius_m;
  auto set = [&](const std::string& across_name, double value) {
    const auto [col, f] = model_.across(across_name);
    y0[static_cast<std::size_t>(col)] = value / f;
  };
  set("vehicle.body.road.v", v_start_m_s_);
  set(names_.output_speed, w_wheel);
  set("vehicle.side_shaft_l.flange_a.w", w_wheel);
  set("vehicle.side_shaft_r.flange_a.w", w_wheel);
  set("vehicle.wheel_rl.hub.w", w_wheel);
  set("vehicle.wheel_rr.hub.w", w_wheel);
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

void Erad2450Vehicle::collect_stored_energy_terms() {
  const auto& P = model_.parameters();
  for (const InertialBody& body : inertial_bodies(model_)) {
    const auto [col, f] = model_.across(body.speed);
    kinetic_terms_.push_back({col, f, P.index_of(body.inertia)});
  }
  for (const auto& c : model_.components())
    if (dynamic_cast<const SideShaft*>(c.get()))
      spring_terms_.push_back({model_.index_of(c->name() + ".phi"), 1.0, P.index_of(c->name() + ".c")});
}

double Erad2450Vehicle::stored_energy_J(const std::vector<QuadraticTerm>& terms, const double* y) const {
  double E = 0.0;
  for (const auto& q : terms) {
    const double x = q.factor * y[q.column];
    E += 0.5 * model_.parameters().value(q.parameter) * x * x;
  }
  return E;
}

double Erad2450Vehicle::kinetic_energy_J(const double* y) const { return stored_energy_J(kinetic_terms_, y); }

double Erad2450Vehicle::spring_energy_J(const double* y) const { return stored_energy_J(spring_terms_, y); }

double Erad2450Vehicle::effective_mass_kg() const {
  // Every speed of a rolling vehicle at 1 m/s: 2 E_kin / v^2 = m + sum J (w / v)^2.
  std::vector<double> y(static_cast<std::size_t>(model_.size()), 0.0);
  const double w_wheel = 1.0 / options_.wheel_radius_m;
  auto set = [&](const std::string& across_name, double value) {
    const auto [col, f] = model_.across(across_name);
    y[static_cast<std::size_t>(col)] = value / f;
  };
  set("vehicle.body.road.v", 1.0);
  set(names_.output_speed, w_wheel);
  set("vehicle.wheel_rl.hub.w", w_wheel);
  set("vehicle.wheel_rr.hub.w", w_wheel);
  return 2.0 * kinetic_energy_J(y.data());
}

EnergyTerms Erad2450Vehicle::energy_terms(const Result& r, std::size_t s) const {
  // Column lookups by name once per run (a run has thousands of samples).
  if (meter_columns_.empty()) {
    for (const std::string* name : {&names_.e_battery, &names_.e_discharge, &names_.e_regen, &names_.e_batt_loss, &names_.e_machine,
                                     &names_.e_gearbox, &names_.e_shaft, &names_.e_brake_front, &names_.e_brake_rear, &names_.e_road,
                                     &names_.e_slip, &names_.e_slope, &names_.e_wheel_drive, &names_.e_wheel_brake})
      meter_columns_[*name] = name->empty() ? -1 : r.column_index(*name);
    for (const auto& k : names_.e_kinetic) meter_columns_[k.work] = r.column_index(k.work);
  }
  auto at = [&](const std::string& name) {
    const int c = meter_columns_.at(name);
    return c < 0 ? 0.0 : r.value(s, c);
  };
  EnergyTerms e;
  e.battery_J = at(names_.e_battery) - r.value(0, meter_columns_.at(names_.e_battery));
  e.battery_discharge_J = at(names_.e_discharge);
  e.battery_regen_J = at(names_.e_regen);
  e.battery_loss_J = at(names_.e_batt_loss);
  e.machine_loss_J = at(names_.e_machine);
  e.gearbox_loss_J = at(names_.e_gearbox);
  e.side_shaft_damping_J = at(names_.e_shaft);
  e.brake_front_J = at(names_.e_brake_front);
  e.brake_rear_J = at(names_.e_brake_rear);
  e.road_loss_J = at(names_.e_road);
  e.tyre_slip_J = at(names_.e_slip);
  e.slope_J = at(names_.e_slope);
  e.wheel_drive_J = at(names_.e_wheel_drive);
  e.wheel_brake_J = at(names_.e_wheel_brake);
  for (const auto& k : names_.e_kinetic) e.kinetic_change_J += at(k.work);
  const double* y0 = r.row(0);
  const double* y = r.row(s);
  e.kinetic_change_states_J = kinetic_energy_J(y) - kinetic_energy_J(y0);
  e.spring_change_J = spring_energy_J(y) - spring_energy_J(y0);
  e.residual_J = e.battery_J - e.sum_of_terms_J();
  const double scale = std::max({std::abs(e.battery_J), e.battery_discharge_J, std::abs(e.kinetic_change_J), 1.0});
  e.relative_error = std::abs(e.residual_J) / scale;
  e.kinetic_integration_error = std::abs(e.kinetic_change_states_J - e.kinetic_change_J) / scale;
  return e;
}

CycleResult Erad2450Vehicle::simulate() {
  const auto t_wall = std::chrono::steady_clock::now();
  model_.reset_modes();
  // The kinetic work meters carry copies of the inertias and masses: take the current values (after --set).
  for (const auto& k : names_.e_kinetic) model_.parameters().set(k.meter_parameter, model_.parameters().value(k.body_parameter));
  TransientOptions solver_options = options_.solver;
  const auto& us = model_.unknowns();
  if (options_.apply_default_absolute_tolerances) {
    for (const auto& [name, tol] : VehicleOptions::default_absolute_tolerances())
      if (!solver_options.absolute_tolerances.count(name) &&
          std::any_of(us.begin(), us.end(), [&](const auto& u) { return u.name == name; }))
        solver_options.absolute_tolerances[name] = tol;
    for (const auto& [unit, tol] : VehicleOptions::default_unit_tolerances()) solver_options.unit_absolute_tolerances.emplace(unit, tol);
  }
  // IDAS must not step over a feature of the trace: at standstill its steps grew to 24 s, and one stepped over a
  // whole 18 s micro-trip (WLTC 512-530 s) that starts and ends at rest, so the car never drove it. The step is
  // capped at the trace's shortest sample interval (1 s for WLTC and NEDC) unless solver.max_step is set.
  if (!(solver_options.max_step > 0.0)) solver_options.max_step = cycle_.min_sample_interval_s();
  TransientSolver solver(model_, solver_options);
  const std::vector<double> y0 = initial_state();
  CycleResult out;
  out.cycle = cycle_.name;
  out.gearbox = options_.gearbox;
  out.unknowns = model_.size();
  out.raw = solver.simulate(cycle_.time_s.front(), output_times(), y0, std::vector<double>(y0.size(), 0.0));
  out.stats = out.raw.stats;
  const Result& r = out.raw;
  const std::size_t n = r.num_samples();
  out.time_s = r.times();
  out.duration_s = out.time_s.back() - out.time_s.front();
  const int nu = model_.size();
  std::vector<double> y(static_cast<std::size_t>(nu)), zero(static_cast<std::size_t>(nu), 0.0);

  auto col = [&](const std::string& name) {
    const int c = r.column_index(name);
    std::vector<double> v(n);
    for (std::size_t s = 0; s < n; ++s) v[s] = r.value(s, c);
    return v;
  };
  auto across_col = [&](const std::string& name, double scale) {
    const auto [c, f] = model_.across(name);
    std::vector<double> v(n);
    for (std::size_t s = 0; s < n; ++s) v[s] = scale * f * r.value(s, c);
    return v;
  };
  std::vector<double> v_kmh = col(names_.v), v_ref_kmh = col(names_.v_ref);
  for (auto& x : v_kmh) x *= 3.6;
  for (auto& x : v_ref_kmh) x *= 3.6;
  const auto n_out = across_col(names_.output_speed, 30.0 / std::acos(-1.0));
  const auto n_m = across_col(names_.machine_speed, 30.0 / std::acos(-1.0));
  const auto T_out = col(names_.out_torque);
  out.series.push_back({"v_ref_kmh", v_ref_kmh});
  out.series.push_back({"v_kmh", v_kmh});
  out.series.push_back({"slope_pct", col(names_.slope)});
  out.series.push_back({"accelerate", col(names_.accelerate)});
  out.series.push_back({"brake", col(names_.brake)});
  out.series.push_back({"machine_speed_rpm", n_m});
  out.series.push_back({"machine_torque_Nm", col(names_.machine_tau)});
  out.series.push_back({"battery_power_W", col(names_.machine_P_el)});
  out.series.push_back({"T_regen_wheel_Nm", col(names_.T_regen)});
  out.series.push_back({"T_brake_demand_wheel_Nm", col(names_.T_demand)});
  out.series.push_back({"output_speed_rpm", n_out});
  out.series.push_back({"output_torque_Nm", T_out});
  {
    auto pl = col(names_.hub_power_l), pr = col(names_.hub_power_r);
    for (std::size_t s = 0; s < n; ++s) pl[s] += pr[s];
    out.series.push_back({"wheel_power_W", pl});
  }
  out.series.push_back({"F_roll_N", col(names_.F_roll)});
  out.series.push_back({"F_aero_N", col(names_.F_aero)});

  // Temperatures and losses per source.
  std::vector<std::vector<double>> temps(nodes_.temperature_unknowns.size(), std::vector<double>(n));
  for (const auto& src : parts_.losses) {
    out.loss_columns.push_back(src.column);
    out.loss_classes.push_back(src.loss_class);
  }
  std::vector<std::vector<double>> loss(parts_.losses.size(), std::vector<double>(n));
  std::vector<double> total(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (int i = 0; i < nu; ++i) y[static_cast<std::size_t>(i)] = r.value(s, i);
    for (std::size_t k = 0; k < nodes_.temperature_unknowns.size(); ++k) {
      const auto [c, f] = model_.across(nodes_.temperature_unknowns[k].second);
      temps[k][s] = units::kelvin_to_celsius(f * y[static_cast<std::size_t>(c)]);
    }
    for (std::size_t k = 0; k < parts_.losses.size(); ++k) {
      const double q = -model_.flow_into(parts_.losses[k].heat_port, out.time_s[s], y.data(), zero.data());
      loss[k][s] = q;
      total[s] += q;
    }
  }
  for (std::size_t k = 0; k < temps.size(); ++k) out.series.push_back({"T_" + nodes_.temperature_unknowns[k].first + "_C", temps[k]});
  out.series.push_back({"loss_total_W", total});
  std::map<std::string, std::vector<double>> class_traces;
  for (std::size_t k = 0; k < loss.size(); ++k) {
    out.series.push_back({out.loss_columns[k], loss[k]});
    out.source_energy_Wh[out.loss_columns[k]] = trapezoid(out.time_s, loss[k]) / 3600.0;
    auto& ct = class_traces[out.loss_classes[k]];
    if (ct.empty()) ct.assign(n, 0.0);
    for (std::size_t s = 0; s < n; ++s) ct[s] += loss[k][s];
  }
  double class_total = 0.0;
  for (const auto& [cls, trace] : class_traces) {
    out.class_energy_Wh[cls] = trapezoid(out.time_s, trace) / 3600.0;
    class_total += out.class_energy_Wh[cls];
  }
  for (const auto& [cls, Wh] : out.class_energy_Wh) out.class_share[cls] = class_total > 0.0 ? Wh / class_total : 0.0;
  class_traces["total"] = total;
  out.dwell = vehicle::classify_dwell(out.time_s, T_out, n_out, class_traces);

  // Figures.
  out.distance_km = r.final_value(names_.distance) / 1000.0;
  {
    vehicle::DriveCycle c = cycle_;
    out.cycle_distance_km = c.distance_km();
  }
  double se2 = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    const double e = v_ref_kmh[s] - v_kmh[s];
    out.speed_max_error_kmh = std::max(out.speed_max_error_kmh, std::abs(e));
    se2 += e * e;
  }
  out.speed_rms_error_kmh = std::sqrt(se2 / static_cast<double>(n));
  {
    std::vector<double> aT(n);
    for (std::size_t s = 0; s < n; ++s) aT[s] = std::abs(T_out[s]);
    out.mean_abs_output_torque_Nm = trapezoid(out.time_s, aT) / out.duration_s;
    out.mean_output_speed_rpm = trapezoid(out.time_s, n_out) / out.duration_s;
  }
  for (std::size_t k = 0; k < nodes_.temperature_unknowns.size(); ++k)
    if (nodes_.temperature_unknowns[k].first == "oil") {
      out.oil_temp_min_C = *std::min_element(temps[k].begin(), temps[k].end());
      out.oil_temp_max_C = *std::max_element(temps[k].begin(), temps[k].end());
      out.oil_temp_end_C = temps[k].back();
    }

  // Energy balance (integrator states; kinetic and spring energy from the states), at the end and, as a trace,
  // at every sample (where the balance drifts, if it does).
  out.energy = energy_terms(r, n - 1);
  const EnergyTerms& e = out.energy;
  {
    std::vector<double> res(n);
    for (std::size_t s = 0; s < n; ++s) res[s] = energy_terms(r, s).residual_J;
    out.series.push_back({"energy_balance_residual_J", std::move(res)});
  }
  out.loss_energy_Wh = e.gearbox_loss_J / 3600.0;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return out;
}

}  // namespace edrive::erad2450
