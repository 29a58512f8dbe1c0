#include "models/examples/example_catalog.h"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/examples/msl_coupled_clutches.h"
#include "models/examples/msl_first.h"
#include "models/examples/msl_friction.h"
#include "models/examples/msl_two_masses.h"
#include "solver/transient_solver.h"

namespace edrive::models {

void ExampleModel::add_column(const std::string& name, const std::vector<std::pair<std::string, double>>& terms,
                              double offset) {
  ExampleColumn c;
  c.name = name;
  c.offset = offset;
  for (const auto& [var, factor] : terms) {
    // A port's across value (any port of a node or kinematic cluster, with its speed ratio) or an own unknown.
    std::pair<int, double> resolved{-1, 0.0};
    try {
      resolved = model.across(var);
    } catch (const ModelError&) {
      resolved = {model.index_of(var), 1.0};
    }
    c.terms.emplace_back(resolved.first, factor * resolved.second);
  }
  columns.push_back(std::move(c));
}

int ExampleTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError(fmt::format("example table has no column '{}' (columns: {})", name, known));
}

const std::vector<ExampleInfo>& example_catalog() {
  static const std::vector<ExampleInfo> catalog = {
      {"First", "Modelica.Mechanics.Rotational.Examples.First",
       "sine-driven motor inertia, ideal gear, elastic shaft, load inertia, damped bearing", MslFirst::kStopTime_s,
       MslFirst::kInterval_s, [] { return std::unique_ptr<ExampleModel>(new MslFirst()); }},
      {"CoupledClutches", "Modelica.Mechanics.Rotational.Examples.CoupledClutches",
       "four inertias joined by three clutches engaged at different times", MslCoupledClutches::kStopTime_s,
       MslCoupledClutches::kInterval_s, [] { return std::unique_ptr<ExampleModel>(new MslCoupledClutches()); }},
      {"Friction", "Modelica.Mechanics.Rotational.Examples.Friction",
       "drive train with a clutch and a brake; the motor is cut and the brake applied at 0.5 s",
       MslFriction::kStopTime_s, MslFriction::kInterval_s,
       [] { return std::unique_ptr<ExampleModel>(new MslFriction()); }},
      {"TwoMasses", "Modelica.Thermal.HeatTransfer.Examples.TwoMasses",
       "two heat capacities at 100 and 0 degC joined by a thermal conductor", MslTwoMasses::kStopTime_s,
       MslTwoMasses::kInterval_s, [] { return std::unique_ptr<ExampleModel>(new MslTwoMasses()); }},
  };
  return catalog;
}

const ExampleInfo& find_example(const std::string& name) {
  std::string known;
  for (const auto& e : example_catalog()) {
    if (e.name == name || e.modelica_name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw InputError(fmt::format("unknown example '{}' (known: {})", name, known));
}

namespace {

ExampleTable tabulate(const ExampleModel& ex, const Result& r) {
  ExampleTable t;
  t.names.push_back("time");
  for (const auto& c : ex.columns) t.names.push_back(c.name);
  for (std::size_t k = 0; k < r.num_samples(); ++k) {
    std::vector<double> row{r.times()[k]};
    for (const auto& c : ex.columns) {
      double v = c.offset;
      for (const auto& [index, factor] : c.terms) v += factor * r.value(k, index);
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  t.events = r.events;
  t.stats = r.stats;
  return t;
}

}  // namespace

ExampleTable run_example_at(const std::string& name, const std::vector<double>& times, double rtol, double atol) {
  const ExampleInfo& info = find_example(name);
  const std::unique_ptr<ExampleModel> ex = info.build();
  TransientOptions opt;
  opt.rtol = rtol;
  opt.atol = atol;
  TransientSolver solver(ex->model, opt);
  return tabulate(*ex, solver.simulate(0.0, times));
}

ExampleTable run_example(const std::string& name, const ExampleRunOptions& o) {
  const ExampleInfo& info = find_example(name);
  const double stop = o.stop_time_s.value_or(info.stop_time_s);
  const double interval = o.interval_s.value_or(info.interval_s);
  return run_example_at(info.name, TransientSolver::grid(0.0, stop, interval), o.rtol, o.atol);
}

void write_example_csv(const ExampleTable& table, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(fmt::format("{}: cannot open for writing", path));
    for (std::size_t i = 0; i < table.names.size(); ++i) out << (i ? "," : "") << '"' << table.names[i] << '"';
    out << '\n';
    for (const auto& row : table.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << fmt::format("{:.15g}", row[i]);
      out << '\n';
    }
    if (!out) throw InputError(fmt::format("{}: write failed", path));
  }
  // Nothing half-written: rename only a complete file.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(fmt::format("{}: cannot rename from {}", path, tmp));
}

ExampleTable run_example_to_csv(const std::string& name, const std::string& path, const ExampleRunOptions& options) {
  ExampleTable table = run_example(name, options);
  write_example_csv(table, path);
  return table;
}

}  // namespace edrive::models
