#include "models/cli/cycle_command.h"
#include "models/cli/warning_report.h"
#include "models/cli/cli_common.h"
#include "models/cli/shared_options.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/analysis/map_io.h"
#include "models/erad2450/erad2450_vehicle.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/gearbox_variant.h"
#include "models/thermal/loss_table.h"
#include "models/vehicle/cycle_plots.h"
#include "models/vehicle/drive_cycle.h"

namespace edrive::cli {

namespace {
void write_traces(const erad2450::CycleResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  f << "time_s";
  for (const auto& [name, v] : r.series) f << "," << name;
  f << "\n";
  for (std::size_t s = 0; s < r.time_s.size(); ++s) {
    f << fmt::format("{:.6g}", r.time_s[s]);
    for (const auto& [name, v] : r.series) f << "," << fmt::format("{:.6g}", v[s]);
    f << "\n";
  }
  if (!f) throw InputError(fmt::format("{}: write failed", path));
}

void write_classification(const erad2450::CycleResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  const auto& d = r.dwell;
  f << "mode,torque_class,speed_class,torque_lo_Nm,torque_hi_Nm,speed_lo_rpm,speed_hi_rpm,dwell_s";
  std::vector<std::string> classes;
  for (const auto& [cls, m] : d.drive.energy_Wh) classes.push_back(cls);
  for (const auto& c : classes) f << ",loss_" << c << "_Wh";
  f << "\n";
  using Entry = std::pair<const char*, const vehicle::DwellMatrix*>;
  for (const auto& [mode, m] : {Entry{"drive", &d.drive}, Entry{"coast", &d.coast}})
    for (std::size_t i = 0; i < static_cast<std::size_t>(d.n_torque); ++i)
      for (std::size_t j = 0; j < static_cast<std::size_t>(d.n_speed); ++j) {
        f << fmt::format("{},{},{},{:g},{:g},{:g},{:g},{:.4f}", mode, i + 1, j + 1, d.torque_edges_Nm[i], d.torque_edges_Nm[i + 1],
                         d.speed_edges_rpm[j], d.speed_edges_rpm[j + 1], m->time_s[i][j]);
        for (const auto& c : classes) f << fmt::format(",{:.6g}", m->energy_Wh.at(c)[i][j]);
        f << "\n";
      }
  if (!f) throw InputError(fmt::format("{}: write failed", path));
}

std::string cycle_title(const std::string& name) {
  if (name == "wltc") return "WLTC class 3b";
  if (name == "nedc") return "NEDC";
  return name;
}

// One classification matrix as text (loss energy in Wh; rows = torque classes from the top).
void print_matrix(std::ostream& os, const vehicle::DwellClassification& d, const vehicle::DwellMatrix& m, const std::string& cls) {
  os << "    |T_out| [N m] \\ n_out [rpm]";
  for (int j = 0; j < d.n_speed; ++j) os << fmt::format(" {:>6g}", d.speed_edges_rpm[static_cast<std::size_t>(j) + 1]);
  os << "\n";
  const auto& e = m.energy_Wh.at(cls);
  for (int i = d.n_torque - 1; i >= 0; --i) {
    os << fmt::format("    {:>6g}..{:<6g}              ", d.torque_edges_Nm[static_cast<std::size_t>(i)], d.torque_edges_Nm[static_cast<std::size_t>(i) + 1]);
    for (int j = 0; j < d.n_speed; ++j) {
      const double x = e[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      os << (x > 0.0 ? fmt::format(" {:6.2f}", x) : std::string("      ."));
    }
    os << "\n";
  }
}
// The terminal report: run, distance and tracking, energies, losses per class (and per source, the balance and the
// classification tables unless --quiet).
void print_report(std::ostream& os, const erad2450::CycleResult& r, const vehicle::DriveCycle& cycle, const CycleCommandOptions& o) {
  const auto& e = r.energy;
  const double kWh = 3.6e6;
  os << fmt::format("cycle run: {} ({:.0f} s, {:.3f} km, max {:.1f} km/h) with the eRAD2450 SUV, {} gearbox + thermal network, "
                    "ambient and start {:.0f} degC\n",
                    cycle_title(r.cycle), cycle.duration_s(), cycle.distance_km(), cycle.max_speed_kmh(), thermal::to_string(r.gearbox),
                    o.ambient_C);
  os << fmt::format("  IDA + KLU: {} unknowns, {} steps, wall {:.3f} s (real-time factor {:.0f}){}\n", r.unknowns, r.stats.steps,
                    r.wall_s, r.duration_s / std::max(r.wall_s, 1e-9),
                    r.stats.corrector_restarts > 0 ? fmt::format(", {} corrector restart(s)", r.stats.corrector_restarts) : std::string());
  os << fmt::format("  distance {:.3f} km (trace {:.3f} km, {:+.3f} %); speed tracking: max |error| {:.3f} km/h, RMS {:.3f} km/h\n",
                    r.distance_km, r.cycle_distance_km, 100.0 * (r.distance_km / r.cycle_distance_km - 1.0), r.speed_max_error_kmh,
                    r.speed_rms_error_kmh);
  os << fmt::format("  battery: net {:.3f} kWh (discharged {:.3f} kWh, regenerated {:.3f} kWh); at the rear wheels: "
                    "drive {:.3f} kWh, returned by braking {:.3f} kWh\n",
                    e.battery_J / kWh, e.battery_discharge_J / kWh, e.battery_regen_J / kWh, e.wheel_drive_J / kWh,
                    e.wheel_brake_J / kWh);
  os << fmt::format("  gearbox loss energy {:.2f} Wh ({:.2f} kJ); output: mean |torque| {:.1f} N m, mean speed {:.1f} rpm; "
                    "oil {:.1f}..{:.1f} degC\n",
                    r.loss_energy_Wh, e.gearbox_loss_J / 1e3, r.mean_abs_output_torque_Nm, r.mean_output_speed_rpm, r.oil_temp_min_C,
                    r.oil_temp_max_C);
  os << "  loss energy per class:";
  for (const auto& [cls, Wh] : r.class_energy_Wh) os << fmt::format(" {} {:.2f} Wh ({:.1f} %)", cls, Wh, 100.0 * r.class_share.at(cls));
  os << "\n";
  if (r.gearbox == thermal::GearboxVariant::Map) os << "  (map-based gearbox: one loss table, no split into mesh/churning/bearings/seals)\n";
  if (!o.quiet) {
    os << "  loss energy per source:\n";
    for (std::size_t k = 0; k < r.loss_columns.size(); ++k)
      os << fmt::format("    {:<28} {:<9} {:8.3f} Wh\n", r.loss_columns[k], r.loss_classes[k], r.source_energy_Wh.at(r.loss_columns[k]));
    os << fmt::format("  energy balance [kJ]: battery {:.3f} = battery loss {:.3f} + machine loss {:.3f} + gearbox {:.3f} + side-shaft "
                      "damping {:.4f}\n    + brakes front {:.3f} + rear {:.3f} + rolling/aero {:.3f} + tyre slip {:.3f} + slope {:.3f} + kinetic {:+.4f} + "
                      "spring {:+.5f}\n    residual {:.3e} kJ ({:.1e} relative)\n",
                      e.battery_J / 1e3, e.battery_loss_J / 1e3, e.machine_loss_J / 1e3, e.gearbox_loss_J / 1e3,
                      e.side_shaft_damping_J / 1e3, e.brake_front_J / 1e3, e.brake_rear_J / 1e3, e.road_loss_J / 1e3, e.tyre_slip_J / 1e3, e.slope_J / 1e3,
                      e.kinetic_change_J / 1e3, e.spring_change_J / 1e3, e.residual_J / 1e3, e.relative_error);
    os << fmt::format("    kinetic change: metered work {:+.4f} kJ, from the end speeds {:+.4f} kJ: integration error {:.1e} of the "
                      "discharge (--rtol to tighten)\n",
                      e.kinetic_change_J / 1e3, e.kinetic_change_states_J / 1e3, e.kinetic_integration_error);
    for (const char* mode : {"drive", "coast"}) {
      const auto& m = std::string(mode) == "drive" ? r.dwell.drive : r.dwell.coast;
      os << fmt::format("  energy-loss classification, {} (total loss {:.2f} Wh per class of |output torque| x output speed):\n", mode,
                        [&] {
                          double s = 0.0;
                          for (const auto& row : m.energy_Wh.at("total"))
                            for (double x : row) s += x;
                          return s;
                        }());
      print_matrix(os, r.dwell, m, "total");
    }
  }
}

// What the pictures need: the traces per loss class, the temperatures, the shares, the classification.
vehicle::CyclePlotData plot_data(const erad2450::CycleResult& r) {
  vehicle::CyclePlotData pd;
  pd.title = fmt::format("{}, {} gearbox", cycle_title(r.cycle), thermal::to_string(r.gearbox));
  pd.time_s = r.time_s;
  pd.v_ref_kmh = r.trace("v_ref_kmh");
  pd.v_kmh = r.trace("v_kmh");
  pd.class_loss_W["total"] = r.trace("loss_total_W");
  for (const auto& [cls, Wh] : r.class_energy_Wh) {
    std::vector<double> s(r.time_s.size(), 0.0);
    for (std::size_t k = 0; k < r.loss_columns.size(); ++k)
      if (r.loss_classes[k] == cls) {
        const auto& tr = r.trace(r.loss_columns[k]);
        for (std::size_t i = 0; i < s.size(); ++i) s[i] += tr[i];
      }
    pd.class_loss_W[cls] = std::move(s);
  }
  for (const char* node : {"steel", "oil", "housing"}) pd.temperatures_C.push_back({node, r.trace(fmt::format("T_{}_C", node))});
  pd.class_share = r.class_share;
  pd.dwell = &r.dwell;
  return pd;
}

// The --json summary (the keys and every energy term, the classification, the solver statistics).
nlohmann::json summary_json(const erad2450::CycleResult& r, const vehicle::DriveCycle& cycle) {
  const auto& e = r.energy;
  nlohmann::json j;
  j["cycle"] = r.cycle;
  j["cycle_source"] = cycle.source;
  j["gearbox"] = thermal::to_string(r.gearbox);
  j["duration_s"] = r.duration_s;
  j["distance_km"] = r.distance_km;
  j["cycle_distance_km"] = r.cycle_distance_km;
  j["speed_rms_error_kmh"] = r.speed_rms_error_kmh;
  j["speed_max_error_kmh"] = r.speed_max_error_kmh;
  j["loss_energy_Wh"] = r.loss_energy_Wh;
  nlohmann::json shares;
  for (const char* cls : {"mesh", "churning", "bearings", "seals"}) {
    auto it = r.class_share.find(cls);
    shares[cls] = it == r.class_share.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
  }
  for (const auto& [cls, s] : r.class_share)
    if (!shares.contains(cls)) shares[cls] = s;
  j["shares"] = shares;
  j["class_energy_Wh"] = r.class_energy_Wh;
  j["source_energy_Wh"] = r.source_energy_Wh;
  j["mean_abs_output_torque_Nm"] = r.mean_abs_output_torque_Nm;
  j["mean_output_speed_rpm"] = r.mean_output_speed_rpm;
  j["oil_temp_min_C"] = r.oil_temp_min_C;
  j["oil_temp_max_C"] = r.oil_temp_max_C;
  j["oil_temp_end_C"] = r.oil_temp_end_C;
  j["energy_J"] = {{"battery", e.battery_J},
                   {"battery_discharge", e.battery_discharge_J},
                   {"battery_regen", e.battery_regen_J},
                   {"battery_loss", e.battery_loss_J},
                   {"machine_loss", e.machine_loss_J},
                   {"gearbox_loss", e.gearbox_loss_J},
                   {"side_shaft_damping", e.side_shaft_damping_J},
                   {"brake_front", e.brake_front_J},
                   {"brake_rear", e.brake_rear_J},
                   {"road_loss", e.road_loss_J},
                   {"tyre_slip", e.tyre_slip_J},
                   {"slope", e.slope_J},
                   {"kinetic_change", e.kinetic_change_J},
                   {"kinetic_change_states", e.kinetic_change_states_J},
                   {"kinetic_integration_error", e.kinetic_integration_error},
                   {"spring_change", e.spring_change_J},
                   {"wheel_drive", e.wheel_drive_J},
                   {"wheel_brake", e.wheel_brake_J},
                   {"residual", e.residual_J},
                   {"relative_error", e.relative_error}};
  nlohmann::json cl;
  cl["torque_edges_Nm"] = r.dwell.torque_edges_Nm;
  cl["speed_edges_rpm"] = r.dwell.speed_edges_rpm;
  cl["drive_Wh"] = r.dwell.drive.energy_Wh;
  cl["coast_Wh"] = r.dwell.coast.energy_Wh;
  cl["drive_dwell_s"] = r.dwell.drive.time_s;
  cl["coast_dwell_s"] = r.dwell.coast.time_s;
  j["classification"] = cl;
  j["wall_s"] = r.wall_s;
  j["steps"] = r.stats.steps;
  j["solver"] = {{"steps", r.stats.steps},
                 {"residual_evals", r.stats.residual_evals},
                 {"jacobian_evals", r.stats.jacobian_evals},
                 {"nonlinear_iters", r.stats.nonlinear_iters},
                 {"error_test_fails", r.stats.error_test_fails},
                 {"corrector_restarts", r.stats.corrector_restarts}};
  j["unknowns"] = r.unknowns;
  return j;
}

// The command's options as vehicle options; --set NAME=VALUE and --gearbox are checked here.
erad2450::VehicleOptions vehicle_options(const CycleCommandOptions& o) {
  erad2450::VehicleOptions vo;
  vo.ambient_C = o.ambient_C;
  vo.start_temp_C = o.ambient_C;
  vo.output_interval_s = o.interval_s;
  vo.rear_tyre_slip = !o.rigid_wheels;
  if (o.rtol > 0.0) vo.solver.rtol = o.rtol;
  if (o.max_order > 0) vo.solver.max_order = o.max_order;
  if (o.atol > 0.0) {
    // One tolerance for all: the per-name and per-unit defaults would otherwise override it almost everywhere.
    vo.solver.atol = o.atol;
    vo.apply_default_absolute_tolerances = false;
  }
  for (const auto& kv : o.set) {
    const auto [name, value] = parse_name_value(kv, "--set");
    vo.parameters[name] = value;
  }
  vo.gearbox = thermal::parse_gearbox_variant(o.gearbox, "--gearbox");
  if (vo.gearbox == thermal::GearboxVariant::Map && !o.loss_table.empty()) vo.loss_table = thermal::read_loss_table(o.loss_table);
  return vo;
}

}  // namespace

int run_cycle(const CycleCommandOptions& o, std::ostream& os, WarningLog* outer) {
  const std::string model_path = o.model.empty() ? default_model() : o.model;
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(model_path);
  const vehicle::DriveCycle cycle = vehicle::load_drive_cycle(o.cycle, models_dir());
  const erad2450::VehicleOptions vo = vehicle_options(o);
  erad2450::Erad2450Vehicle car(spec, cycle, vo);
  const erad2450::CycleResult r = car.simulate();

  print_report(os, r, cycle, o);

  if (!o.out.empty()) {
    write_traces(r, o.out);
    os << "  traces: " << o.out << "\n";
  }
  if (!o.classification.empty()) {
    write_classification(r, o.classification);
    os << "  classification: " << o.classification << "\n";
  }
  if (!o.plots.empty()) {
    const vehicle::CyclePlotData pd = plot_data(r);
    const auto p = vehicle::plot_cycle(pd, o.plots);
    os << "  pictures: "
       << (p.ok ? o.plots + "/cycle_speed_losses.png, cycle_temperatures.png, cycle_loss_shares.png, cycle_classification_[CLASS_]{drive,coast}.png"
                : p.message)
       << "\n";
  }
  if (!o.json.empty()) {
    nlohmann::json j = summary_json(r, cycle);
    j["warnings"] = warnings_json(r.raw.warnings);
    analysis::write_json(j, o.json);
  }
  finish_warnings(r.raw.warnings, outer, os);
  return 0;
}

void add_cycle_command(CLI::App& app, CommandTable& table) {
  auto o = std::make_shared<CycleCommandOptions>();
  o->model = default_model();
  auto* c = app.add_subcommand("cycle", "the eRAD2450 SUV on a driving cycle: energies, gearbox losses per class, classification");
  c->add_option("--cycle", o->cycle, "wltc | nedc | CSV file with time_s, speed_kmh [, slope_pct]")->capture_default_str();
  c->add_option("--model", o->model, "gearbox data file with a \"thermal\" section")->capture_default_str();
  c->add_option("--gearbox", o->gearbox, "physical | map (the 3-D loss table)")->capture_default_str();
  c->add_option("--loss-table", o->loss_table, "loss table CSV for --gearbox map (default: generated from the model)");
  c->add_option("--ambient", o->ambient_C, "ambient and start temperature [degC]")->capture_default_str();
  c->add_option("--interval", o->interval_s, "output interval [s]")->capture_default_str()->check(CLI::PositiveNumber);
  c->add_option("--out", o->out, "write the time series of everything (CSV)");
  c->add_option("--classification", o->classification, "write the energy-loss classification (CSV)");
  c->add_option("--json", o->json, "write a JSON summary");
  c->add_option("--plots", o->plots, "write pictures into this directory");
  c->add_flag("--rigid-wheels", o->rigid_wheels, "rear wheels rolling without slip (default: tyres with longitudinal slip)");
  c->add_option("--set", o->set, "parameter override NAME=VALUE (full name, e.g. vehicle.side_shaft_l.d=5); repeatable");
  c->add_option("--rtol", o->rtol, "solver relative tolerance (default 1e-4; 1e-6 for reference runs)")->check(CLI::PositiveNumber);
  c->add_option("--atol", o->atol,
                "solver absolute tolerance per unit of each variable's nominal scale, for every unknown (replaces the "
                "per-name and per-unit defaults, docs/vehicle.md \"Solver settings\")")
      ->check(CLI::PositiveNumber);
  c->add_option("--max-order", o->max_order, "highest BDF order of the solver (1..5)")->check(CLI::Range(1, 5));
  c->add_flag("--quiet", o->quiet, kQuietHelp);
  table.add_with_quiet(c, [o](std::ostream& os) { return run_cycle(*o, os); });
}

}  // namespace edrive::cli
