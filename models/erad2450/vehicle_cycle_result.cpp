// The post-processing of a vehicle run into its CycleResult: the signal traces, the temperatures and losses per
// source and class with the dwell classification, the tracking and mean figures, and the energy balance.
#include "models/erad2450/erad2450_vehicle.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/units.h"

namespace edrive::erad2450 {

namespace {

double trapezoid(const std::vector<double>& t, const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) s += 0.5 * (x[k] + x[k - 1]) * (t[k] - t[k - 1]);
  return s;
}

// One unknown over the samples, times `scale`.
std::vector<double> column(const Result& r, const std::string& name, double scale = 1.0) {
  const int c = r.column_index(name);
  std::vector<double> v(r.num_samples());
  for (std::size_t s = 0; s < v.size(); ++s) v[s] = r.value(s, c);
  if (scale != 1.0)
    for (auto& x : v) x *= scale;
  return v;
}

// A port's across value over the samples (through its cluster factor), times `scale`.
std::vector<double> across_column(const Result& r, const Model& m, const std::string& name, double scale) {
  const auto [c, f] = m.across(name);
  std::vector<double> v(r.num_samples());
  for (std::size_t s = 0; s < v.size(); ++s) v[s] = scale * f * r.value(s, c);
  return v;
}

}  // namespace

double EnergyTerms::sum_of_terms_J() const {
  return battery_loss_J + machine_loss_J + gearbox_loss_J + side_shaft_damping_J + brake_front_J + brake_rear_J + road_loss_J +
         tyre_slip_J + slope_J + kinetic_change_J + spring_change_J;
}

const std::vector<double>& CycleResult::trace(const std::string& name) const {
  for (const auto& [n, v] : series)
    if (n == name) return v;
  throw InputError(fmt::format("cycle result has no trace '{}'", name));
}

void Erad2450Vehicle::add_signal_traces(CycleResult& out) const {
  const Result& r = out.raw;
  const double rpm = 30.0 / std::acos(-1.0);
  out.series.push_back({"v_ref_kmh", column(r, names_.v_ref, 3.6)});
  out.series.push_back({"v_kmh", column(r, names_.v, 3.6)});
  out.series.push_back({"slope_pct", column(r, names_.slope)});
  out.series.push_back({"accelerate", column(r, names_.accelerate)});
  out.series.push_back({"brake", column(r, names_.brake)});
  out.series.push_back({"machine_speed_rpm", across_column(r, model_, names_.machine_speed, rpm)});
  out.series.push_back({"machine_torque_Nm", column(r, names_.machine_tau)});
  out.series.push_back({"battery_power_W", column(r, names_.machine_P_el)});
  out.series.push_back({"T_regen_wheel_Nm", column(r, names_.T_regen)});
  out.series.push_back({"T_brake_demand_wheel_Nm", column(r, names_.T_demand)});
  out.series.push_back({"output_speed_rpm", across_column(r, model_, names_.output_speed, rpm)});
  out.series.push_back({"output_torque_Nm", column(r, names_.out_torque)});
  auto wheel_power = column(r, names_.hub_power_l);
  const auto right = column(r, names_.hub_power_r);
  for (std::size_t s = 0; s < wheel_power.size(); ++s) wheel_power[s] += right[s];
  out.series.push_back({"wheel_power_W", wheel_power});
  out.series.push_back({"F_roll_N", column(r, names_.F_roll)});
  out.series.push_back({"F_aero_N", column(r, names_.F_aero)});
}

namespace {

// The node temperatures [degC] and the loss of every source [W] at every sample (the losses evaluated from the
// state: the heat each loss component gives off through its heat port).
struct LossSamples {
  std::vector<std::vector<double>> temperatures_C, loss_W;
  std::vector<double> total_W;
};

LossSamples sample_losses(const Result& r, const Model& m, const gearbox::GearboxParts& parts, const thermal::ThermalNodes& nodes) {
  const std::size_t n = r.num_samples();
  const int nu = m.size();
  LossSamples out;
  out.temperatures_C.assign(nodes.temperature_unknowns.size(), std::vector<double>(n));
  out.loss_W.assign(parts.losses.size(), std::vector<double>(n));
  out.total_W.assign(n, 0.0);
  std::vector<double> y(static_cast<std::size_t>(nu)), zero(static_cast<std::size_t>(nu), 0.0);
  // The gearbox's loss components have no modes: their heat flows at the recorded states need no run's modes.
  Workspace ws = m.make_workspace();
  for (std::size_t s = 0; s < n; ++s) {
    for (int i = 0; i < nu; ++i) y[static_cast<std::size_t>(i)] = r.value(s, i);
    for (std::size_t k = 0; k < nodes.temperature_unknowns.size(); ++k) {
      const auto [c, f] = m.across(nodes.temperature_unknowns[k].second);
      out.temperatures_C[k][s] = units::kelvin_to_celsius(f * y[static_cast<std::size_t>(c)]);
    }
    for (std::size_t k = 0; k < parts.losses.size(); ++k) {
      const double q = -m.flow_into(ws, parts.losses[k].heat_port, r.times()[s], y.data(), zero.data());
      out.loss_W[k][s] = q;
      out.total_W[s] += q;
    }
  }
  return out;
}

}  // namespace

void Erad2450Vehicle::add_temperature_and_loss_traces(CycleResult& out) const {
  const auto& parts = gearbox_.parts;
  const auto& nodes = gearbox_.nodes;
  for (const auto& src : parts.losses) {
    out.loss_columns.push_back(src.column);
    out.loss_classes.push_back(src.loss_class);
  }
  const LossSamples L = sample_losses(out.raw, model_, parts, nodes);
  for (std::size_t k = 0; k < L.temperatures_C.size(); ++k) {
    const auto& T = L.temperatures_C[k];
    out.series.push_back({"T_" + nodes.temperature_unknowns[k].first + "_C", T});
    if (nodes.temperature_unknowns[k].first != "oil") continue;
    out.oil_temp_min_C = *std::min_element(T.begin(), T.end());
    out.oil_temp_max_C = *std::max_element(T.begin(), T.end());
    out.oil_temp_end_C = T.back();
  }
  out.series.push_back({"loss_total_W", L.total_W});
  std::map<std::string, std::vector<double>> class_traces;
  for (std::size_t k = 0; k < L.loss_W.size(); ++k) {
    out.series.push_back({out.loss_columns[k], L.loss_W[k]});
    out.source_energy_Wh[out.loss_columns[k]] = trapezoid(out.time_s, L.loss_W[k]) / 3600.0;
    auto& ct = class_traces[out.loss_classes[k]];
    if (ct.empty()) ct.assign(L.total_W.size(), 0.0);
    for (std::size_t s = 0; s < ct.size(); ++s) ct[s] += L.loss_W[k][s];
  }
  double class_total = 0.0;
  for (const auto& [cls, trace] : class_traces) {
    out.class_energy_Wh[cls] = trapezoid(out.time_s, trace) / 3600.0;
    class_total += out.class_energy_Wh[cls];
  }
  for (const auto& [cls, Wh] : out.class_energy_Wh) out.class_share[cls] = class_total > 0.0 ? Wh / class_total : 0.0;
  class_traces["total"] = L.total_W;
  out.dwell = vehicle::classify_dwell(out.time_s, out.trace("output_torque_Nm"), out.trace("output_speed_rpm"), class_traces);
}

void Erad2450Vehicle::add_tracking_and_means(CycleResult& out) const {
  out.distance_km = out.raw.final_value(names_.meters.distance) / 1000.0;
  out.cycle_distance_km = cycle_.distance_km();
  const auto& v_ref = out.trace("v_ref_kmh");
  const auto& v = out.trace("v_kmh");
  const std::size_t n = v.size();
  double se2 = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    const double e = v_ref[s] - v[s];
    out.speed_max_error_kmh = std::max(out.speed_max_error_kmh, std::abs(e));
    se2 += e * e;
  }
  out.speed_rms_error_kmh = std::sqrt(se2 / static_cast<double>(n));
  const auto& T_out = out.trace("output_torque_Nm");
  std::vector<double> abs_T(n);
  for (std::size_t s = 0; s < n; ++s) abs_T[s] = std::abs(T_out[s]);
  out.mean_abs_output_torque_Nm = trapezoid(out.time_s, abs_T) / out.duration_s;
  out.mean_output_speed_rpm = trapezoid(out.time_s, out.trace("output_speed_rpm")) / out.duration_s;
}

EnergyTerms Erad2450Vehicle::energy_terms(const Result& r, std::size_t s) const {
  const vehicle::BalanceMeters& M = names_.meters;
  // Column lookups by name once per run (a run has thousands of samples).
  if (meter_columns_.empty()) {
    for (const std::string* name : {&M.battery, &M.discharge, &M.regen, &M.battery_loss, &M.machine_loss, &M.gearbox_loss,
                                     &M.side_shaft_damping, &M.brake_front, &M.brake_rear, &M.road_loss, &M.tyre_slip, &M.slope,
                                     &M.wheel_drive, &M.wheel_brake})
      meter_columns_[*name] = name->empty() ? -1 : r.column_index(*name);
    for (const auto& k : M.kinetic) meter_columns_[k.work] = r.column_index(k.work);
  }
  auto at = [&](const std::string& name) {
    const int c = meter_columns_.at(name);
    return c < 0 ? 0.0 : r.value(s, c);
  };
  EnergyTerms e;
  e.battery_J = at(M.battery) - r.value(0, meter_columns_.at(M.battery));
  e.battery_discharge_J = at(M.discharge);
  e.battery_regen_J = at(M.regen);
  e.battery_loss_J = at(M.battery_loss);
  e.machine_loss_J = at(M.machine_loss);
  e.gearbox_loss_J = at(M.gearbox_loss);
  e.side_shaft_damping_J = at(M.side_shaft_damping);
  e.brake_front_J = at(M.brake_front);
  e.brake_rear_J = at(M.brake_rear);
  e.road_loss_J = at(M.road_loss);
  e.tyre_slip_J = at(M.tyre_slip);
  e.slope_J = at(M.slope);
  e.wheel_drive_J = at(M.wheel_drive);
  e.wheel_brake_J = at(M.wheel_brake);
  for (const auto& k : M.kinetic) e.kinetic_change_J += at(k.work);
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


void Erad2450Vehicle::add_energy_balance(CycleResult& out) const {
  // At the end and, as a trace, at every sample (where the balance drifts, if it does).
  const std::size_t n = out.raw.num_samples();
  out.energy = energy_terms(out.raw, n - 1);
  std::vector<double> residual(n);
  for (std::size_t s = 0; s < n; ++s) residual[s] = energy_terms(out.raw, s).residual_J;
  out.series.push_back({"energy_balance_residual_J", std::move(residual)});
  out.loss_energy_Wh = out.energy.gearbox_loss_J / 3600.0;
}

}  // namespace edrive::erad2450
