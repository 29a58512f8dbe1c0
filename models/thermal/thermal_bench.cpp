#include "models/thermal/thermal_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "components/rotary/speed_sensor.h"
#include "components/rotary/speed_source.h"
#include "components/rotary/torque_sensor.h"
#include "components/rotary/torque_source.h"
#include "components/signal/first_order.h"
#include "components/signal/integrator.h"
#include "components/signal/time_table.h"
#include "components/thermal/heat_flow_sensor.h"
#include "lib/error.h"
#include "lib/grid_table.h"
#include "lib/units.h"

namespace edrive::thermal {

const std::vector<double>& ThermalRunResult::temperature(const std::string& node) const {
  for (const auto& [name, trace] : temperatures_C)
    if (name == node) return trace;
  throw InputError(fmt::format("no temperature trace '{}' (steel, oil, housing, ambient)", node));
}

ThermalBench::ThermalBench(const gearbox::GearboxSpec& spec, const BenchRun& run, const ThermalBenchOptions& options)
    : ThermalBench(spec, [&spec](System& s) { return gearbox::build_gearbox(s, spec); }, run, options) {}

ThermalBench::ThermalBench(const gearbox::GearboxSpec& spec, const GearboxFactory& build, const BenchRun& run,
                           const ThermalBenchOptions& options)
    : model_("thermal_bench"), run_(run), options_(options) {
  validate_bench_run(run_, run_.source.empty() ? "bench run" : run_.source);
  if (!spec.thermal)
    throw InputError(fmt::format("{}: the gearbox data file has no \"thermal\" section (needed for a thermal run)", spec.source));
  const auto oil_it = spec.lubricants.find(spec.oil);
  if (oil_it == spec.lubricants.end()) throw InputError(fmt::format("{}: unknown gearbox oil '{}'", spec.source, spec.oil));
  if (options_.start_temp_C) T_start_K_ = units::celsius_to_kelvin(*options_.start_temp_C);
  else if (run_.has_measured_oil()) {
    // The measured oil temperature averaged over the first 10 s (a single sample would carry its noise).
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < run_.time_s.size() && run_.time_s[i] <= run_.time_s.front() + 10.0; ++i, ++n) sum += run_.oil_temp_C[i];
    T_start_K_ = units::celsius_to_kelvin(sum / n);
  }
  else T_start_K_ = units::celsius_to_kelvin(run_.has_ambient() ? run_.ambient_C.front() : options_.ambient_C);

  auto& gearbox = model_.add_subsystem("gearbox");
  parts_ = build(gearbox);
  if (!parts_.oil.valid()) throw ModelError("gearbox has no loss component with a heat port");
  auto& network = model_.add_subsystem("thermal");
  nodes_ = build_thermal_network(network, *spec.thermal, oil_it->second, T_start_K_);

  // Inputs from the run's time series (SI), optionally through a first-order lag.
  std::vector<double> w_out(run_.time_s.size());
  for (std::size_t i = 0; i < w_out.size(); ++i) w_out[i] = units::rpm_to_rad_s(run_.output_speed_rpm[i]);
  auto& torque_table = model_.add<TimeTable>("input_torque_table", run_.time_s, run_.input_torque_Nm, "N.m");
  auto& speed_table = model_.add<TimeTable>("output_speed_table", run_.time_s, w_out, "rad/s");
  auto& motor = model_.add<TorqueSource>("input_motor");
  auto& sensor = model_.add<TorqueSensor>("output_torque");
  auto& load = model_.add<SpeedSource>("output_drive");
  if (options_.input_lag_s > 0.0) {
    auto& lag_T = model_.add<FirstOrder>("input_torque_lag", 1.0, options_.input_lag_s, run_.input_torque_Nm.front());
    auto& lag_w = model_.add<FirstOrder>("output_speed_lag", 1.0, options_.input_lag_s, w_out.front());
    model_.connect(torque_table.y, lag_T.u);
    model_.connect(lag_T.y, motor.tau);
    model_.connect(speed_table.y, lag_w.u);
    model_.connect(lag_w.y, load.w_ref);
  } else {
    model_.connect(torque_table.y, motor.tau);
    model_.connect(speed_table.y, load.w_ref);
  }
  model_.connect(motor.flange, parts_.input);
  model_.connect(parts_.output, sensor.flange_a);
  auto& splash = model_.add<SpeedSensor>("input_speed");
  model_.connect(parts_.input, splash.flange);
  model_.connect(splash.w, nodes_.splash_speed);
  model_.connect(sensor.flange_b, load.flange);

  // Ambient temperature [K].
  std::vector<double> amb(run_.time_s.size(), units::celsius_to_kelvin(options_.ambient_C));
  if (run_.has_ambient())
    for (std::size_t i = 0; i < amb.size(); ++i) amb[i] = units::celsius_to_kelvin(run_.ambient_C[i]);
  auto& ambient_table = model_.add<TimeTable>("ambient_table", run_.time_s, amb, "K");
  model_.connect(ambient_table.y, nodes_.ambient_temperature);

  // The losses reach the network through a heat-flow meter.
  auto& meter = model_.add<HeatFlowSensor>("loss_heat");
  model_.connect(parts_.oil, meter.port_a);
  model_.connect(meter.port_b, nodes_.loss_node);
  for (const auto& probe : parts_.housing_probes) model_.connect(probe, nodes_.housing);
  if (options_.energy_meters) {
    auto& e_loss = model_.add<Integrator>("loss_energy", 1.0, 0.0, 1e5);
    auto& e_amb = model_.add<Integrator>("ambient_energy", 1.0, 0.0, 1e5);
    model_.connect(meter.Q_flow, e_loss.u);
    model_.connect(SignalOutput{model_.resolve_port(nodes_.ambient_heat_unknown)}, e_amb.u);
    loss_energy_unknown_ = e_loss.name() + ".y";
    ambient_energy_unknown_ = e_amb.name() + ".y";
  }
  model_.assemble();
}

double ThermalBench::stored_heat_J(const double* y) const {
  double U = 0.0;
  for (std::size_t k = 0; k < nodes_.temperature_unknowns.size(); ++k) {
    const auto [col, f] = model_.across(nodes_.temperature_unknowns[k].second);
    U += nodes_.stored_heat_change[k](T_start_K_, f * y[col]);
  }
  return U;
}

std::vector<double> ThermalBench::initial_state() const {
  std::vector<double> y0 = model_.start_values();
  // Temperature nodes without a capacity (the ambient side of the meters) have no start of their own.
  for (int i = 0; i < model_.size(); ++i)
    if (model_.unknowns()[static_cast<std::size_t>(i)].unit == "K") y0[static_cast<std::size_t>(i)] = T_start_K_;
  const auto& out_port = parts_.output;
  const auto [col, f] = model_.across(out_port.owner->name() + "." + out_port.owner->port(out_port.index).name + ".w");
  y0[static_cast<std::size_t>(col)] = units::rpm_to_rad_s(run_.output_speed_rpm.front()) / f;
  return y0;
}

std::vector<double> ThermalBench::output_times() const {
  if (options_.output_interval_s > 0.0)
    return TransientSolver::grid(run_.time_s.front(), run_.time_s.back(), options_.output_interval_s);
  return {run_.time_s.begin() + 1, run_.time_s.end()};
}

ThermalRunResult ThermalBench::simulate() {
  const auto t_wall = std::chrono::steady_clock::now();
  // The solver runs in a fresh workspace: the modes start at their initial values on every run.
  TransientSolver solver(model_, options_.solver);
  if (!options_.sensitivity_params.empty()) {
    SensitivityOptions so;
    so.error_control = options_.sensitivity_error_control;
    solver.enable_sensitivities(options_.sensitivity_params, so);
  }
  ThermalRunResult out;
  out.raw = solver.simulate(run_.time_s.front(), output_times(), initial_state(),
                            std::vector<double>(static_cast<std::size_t>(model_.size()), 0.0));
  out.stats = out.raw.stats;
  warnings_.merge(out.raw.warnings);
  const Result& r = out.raw;
  const std::size_t n = r.num_samples();
  out.time_s = r.times();
  const int nu = model_.size();
  std::vector<double> y(static_cast<std::size_t>(nu)), zero(static_cast<std::size_t>(nu), 0.0);
  // The loss components have no modes: their heat flows at the recorded states need no run's modes.
  Workspace ws = model_.make_workspace();
  for (const auto& [node, unknown] : nodes_.temperature_unknowns) out.temperatures_C.push_back({node, std::vector<double>(n)});
  out.temperatures_C.push_back({"ambient", std::vector<double>(n)});
  for (const auto& src : parts_.losses) {
    out.loss_columns.push_back(src.column);
    out.loss_classes.push_back(src.loss_class);
  }
  out.loss_W.assign(parts_.losses.size(), std::vector<double>(n));
  out.total_loss_W.assign(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (int i = 0; i < nu; ++i) y[static_cast<std::size_t>(i)] = r.value(s, i);
    for (std::size_t k = 0; k < nodes_.temperature_unknowns.size(); ++k) {
      const auto [col, f] = model_.across(nodes_.temperature_unknowns[k].second);
      out.temperatures_C[k].second[s] = units::kelvin_to_celsius(f * y[static_cast<std::size_t>(col)]);
    }
    out.temperatures_C.back().second[s] = units::kelvin_to_celsius(model_.local_value(nodes_.ambient, y.data()));
    for (std::size_t k = 0; k < parts_.losses.size(); ++k) {
      const double q = -model_.flow_into(ws, parts_.losses[k].heat_port, out.time_s[s], y.data(), zero.data());
      out.loss_W[k][s] = q;
      out.total_loss_W[s] += q;
    }
  }
  for (std::size_t k = 0; k < parts_.losses.size(); ++k) {
    double E = 0.0;
    for (std::size_t s = 1; s < n; ++s) E += 0.5 * (out.loss_W[k][s] + out.loss_W[k][s - 1]) * (out.time_s[s] - out.time_s[s - 1]);
    out.class_energy_Wh[out.loss_classes[k]] += E / 3600.0;
  }
  for (int i = 0; i < nu; ++i) y[static_cast<std::size_t>(i)] = r.value(n - 1, i);
  out.stored_energy_J = stored_heat_J(y.data());
  if (options_.energy_meters) {
    out.loss_energy_J = r.final_value(loss_energy_unknown_);
    out.ambient_energy_J = r.final_value(ambient_energy_unknown_);
  }
  if (!options_.sensitivity_params.empty()) {
    out.sensitivities = solver.sensitivities();
    const auto [col, f] = model_.across(nodes_.temperature_unknowns[1].second);  // the oil node
    for (std::size_t j = 0; j < options_.sensitivity_params.size(); ++j) {
      std::vector<double> row(n);
      for (std::size_t s = 0; s < n; ++s) row[s] = f * out.sensitivities.value(s, static_cast<int>(j), col);
      out.oil_temp_sensitivity.push_back(std::move(row));
    }
  }
  const auto& oil = out.temperature("oil");
  out.oil_temp_max_C = *std::max_element(oil.begin(), oil.end());
  out.oil_temp_end_C = oil.back();
  if (run_.has_measured_oil()) {
    // Compare at the run's own samples (interpolating the simulated trace if the output grid differs).
    const Table1D sim("simulated oil temperature", {out.time_s}, oil, Interpolation::Linear, Extrapolation::Hold);
    double sum = 0.0, sum2 = 0.0, mx = 0.0;
    for (std::size_t i = 0; i < run_.time_s.size(); ++i) {
      const double d = sim(run_.time_s[i]) - run_.oil_temp_C[i];
      out.oil_deviation_C.push_back(d);
      sum += d;
      mx = std::max(mx, std::abs(d));
    }
    const double m = sum / static_cast<double>(run_.time_s.size());
    for (double d : out.oil_deviation_C) sum2 += (d - m) * (d - m);
    out.compared = true;
    out.mean_dev_C = m;
    out.std_dev_C = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(1, run_.time_s.size() - 1)));
    out.max_abs_dev_C = mx;
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return out;
}

}  // namespace edrive::thermal
