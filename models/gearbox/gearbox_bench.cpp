#include "models/gearbox/gearbox_bench.h"

#include <cmath>

#include <fmt/format.h>

#include "components/rotary/speed_source.h"
#include "components/rotary/torque_sensor.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/setpoint_inverse.h"
#include "components/thermal/fixed_temperature.h"
#include "lib/error.h"
#include "lib/units.h"

namespace edrive::gearbox {

GearboxBench::GearboxBench(const GearboxSpec& spec)
    : GearboxBench("bench", [&spec](System& s) { return build_gearbox(s, spec); }) {}

GearboxBench::GearboxBench(const std::string& name, const std::function<GearboxParts(System&)>& build) : model_(name) {
  auto& gearbox = model_.add_subsystem("gearbox");
  parts_ = build(gearbox);
  // Input: torque source commanded by the inverse set-point on the output torque.
  auto& motor = model_.add<TorqueSource>("input_motor");
  auto& control = model_.add<SetpointInverse>("input_torque_control", 50.0, "N.m", 50.0 / parts_.ratio, 10.0);
  auto& sensor = model_.add<TorqueSensor>("output_torque");
  auto& load = model_.add<SpeedSource>("output_drive");
  auto& speed = model_.add<Constant>("output_speed", units::rpm_to_rad_s(900.0), "rad/s");
  auto& oil = model_.add<FixedTemperature>("oil", units::celsius_to_kelvin(40.0));
  model_.connect(motor.flange, parts_.input);
  model_.connect(control.y, motor.tau);
  model_.connect(parts_.output, sensor.flange_a);
  model_.connect(sensor.flange_b, load.flange);
  model_.connect(sensor.tau, control.u);
  model_.connect(speed.y, load.w_ref);
  if (!parts_.oil.valid()) throw ModelError("gearbox has no loss component with a heat port");
  model_.connect(oil.port, parts_.oil);
  for (const auto& probe : parts_.housing_probes) model_.connect(oil.port, probe);  // isothermal bench
  input_ = parts_.input;
  output_ = parts_.output;
  oil_fixed_ = oil.port;
  model_.assemble();
  p_torque_ = model_.parameters().index_of(control.name() + ".setpoint");
  p_speed_ = model_.parameters().index_of(speed.name() + ".k");
  p_temp_ = model_.parameters().index_of(oil.name() + ".T");
  i_tin_ = model_.index_of(control.name() + ".y");
  i_tout_ = model_.index_of(sensor.name() + ".tau_a");
  solver_ = std::make_unique<SteadyStateSolver>(model_);
  y_ = model_.start_values();
}

namespace {
double across_value(const Model& m, const detail::PortHandle& port, const std::vector<double>& y) {
  return m.local_value(port, y.data());
}
}  // namespace

double GearboxBench::loss_at(const std::vector<double>& y) const {
  const double w_in = across_value(model_, input_, y);
  const double w_out = across_value(model_, output_, y);
  return y[static_cast<std::size_t>(i_tin_)] * w_in - y[static_cast<std::size_t>(i_tout_)] * w_out;
}

analysis::MapPoint GearboxBench::solve(const analysis::OperatingPoint& op) {
  if (!(op.output_speed_rpm > 0.0)) throw InputError(fmt::format("output speed must be > 0 rpm (got {})", op.output_speed_rpm));
  const double sign = op.mode == analysis::PowerFlow::Motor ? 1.0 : -1.0;
  auto& P = model_.parameters();
  const double w_out = units::rpm_to_rad_s(op.output_speed_rpm);
  P.set(p_torque_, sign * op.output_torque_Nm);
  P.set(p_speed_, w_out);
  P.set(p_temp_, units::celsius_to_kelvin(op.oil_temp_C));
  // Warm start: the previous solution, with the speeds, the torque command and the temperatures moved to the new point.
  std::vector<double> guess = y_;
  for (int i = 0; i < model_.size(); ++i) {
    const auto& u = model_.unknowns()[static_cast<std::size_t>(i)];
    if (u.unit == "K") guess[static_cast<std::size_t>(i)] = units::celsius_to_kelvin(op.oil_temp_C);
  }
  const double w_out_prev = across_value(model_, output_, y_);
  if (std::abs(w_out_prev) > 1e-9) {
    for (int i = 0; i < model_.size(); ++i)
      if (model_.unknowns()[static_cast<std::size_t>(i)].unit == "rad/s") guess[static_cast<std::size_t>(i)] *= w_out / w_out_prev;
  } else {
    const auto [col, f] = model_.across(output_.owner->name() + "." + output_.owner->port(output_.index).name + ".w");
    guess[static_cast<std::size_t>(col)] = w_out / f;
  }
  const double T_in_prev = guess[static_cast<std::size_t>(i_tin_)];
  const double T_in_new = sign * op.output_torque_Nm / parts_.ratio;
  if (std::abs(T_in_prev) < 1e-9 || T_in_prev * T_in_new < 0.0) guess[static_cast<std::size_t>(i_tin_)] = T_in_new;
  SteadyStateResult res;
  try {
    res = solver_->solve(0.0, guess);
  } catch (const SolverError& e) {
    throw SolverError(fmt::format("operating point {} N m, {} rpm, {} degC, {} mode: {}", op.output_torque_Nm,
                                  op.output_speed_rpm, op.oil_temp_C, analysis::to_string(op.mode), e.what()));
  }
  y_ = res.y;
  // One occasion of the warning log per operating point, at its converged steady state.
  auto where = [&op] {
    return fmt::format("{:g} degC, {:g} rpm, {:g} N m, {}", op.oil_temp_C, op.output_speed_rpm, op.output_torque_Nm,
                       analysis::to_string(op.mode));
  };
  Workspace& ws = solver_->workspace();
  model_.count_warning_occasion(ws, Occasion::OperatingPoint, where, 0.0, y_.data());
  const std::vector<double> zero(y_.size(), 0.0);
  analysis::MapPoint mp;
  mp.op = op;
  const double w_in = across_value(model_, input_, y_);
  const double T_in = y_[static_cast<std::size_t>(i_tin_)];
  const double T_out = y_[static_cast<std::size_t>(i_tout_)];
  mp.input_torque_Nm = std::abs(T_in);
  mp.input_speed_rpm = units::rad_s_to_rpm(w_in);
  mp.loss_W = T_in * w_in - T_out * w_out;
  const double P_in = T_in * w_in, P_out = T_out * w_out;
  mp.efficiency = op.mode == analysis::PowerFlow::Motor ? P_out / P_in : P_in / P_out;
  for (const auto& src : parts_.losses) mp.breakdown.push_back({src.column, -model_.flow_into(ws, src.heat_port, 0.0, y_.data(), zero.data())});
  last_heat_W_ = y_[static_cast<std::size_t>(model_.index_of(oil_fixed_.owner->name() + ".Q_flow"))];
  mp.used_transient_fallback = res.used_transient_fallback;
  return mp;
}

std::vector<analysis::MapPoint> GearboxBench::solve_all(const std::vector<analysis::OperatingPoint>& ops) {
  std::vector<analysis::MapPoint> out;
  out.reserve(ops.size());
  for (const auto& op : ops) out.push_back(solve(op));
  return out;
}

void GearboxBench::set_class_factor(const std::string& loss_class, double factor) {
  auto it = parts_.class_factor_params.find(loss_class);
  if (it == parts_.class_factor_params.end()) throw InputError(fmt::format("unknown loss class '{}' (mesh, churning, bearings, seals)", loss_class));
  for (const auto& name : it->second) model_.parameters().set(name, factor);
}

std::vector<std::string> GearboxBench::loss_classes() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : parts_.class_factor_params) out.push_back(k);
  return out;
}

std::vector<std::string> GearboxBench::breakdown_columns() const {
  std::vector<std::string> out;
  for (const auto& s : parts_.losses) out.push_back(s.column);
  return out;
}

}  // namespace edrive::gearbox
