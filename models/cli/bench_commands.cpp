#include "models/cli/bench_commands.h"
#include "models/cli/cli_common.h"
#include "models/cli/cycle_command.h"
#include "models/cli/measured_input.h"
#include "models/cli/shared_options.h"
#include "models/cli/thermal_command.h"
#include "models/cli/warning_report.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/analysis/calibrate.h"
#include "models/analysis/compare.h"
#include "models/analysis/map_grid.h"
#include "models/analysis/map_io.h"
#include "models/analysis/plots.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::cli {

namespace {

using clock_type = std::chrono::steady_clock;


struct CommonOptions {
  std::string model = default_model();
  std::string factors;  // calibration factors file
  std::string json;
  std::string plots;
  bool quiet = false;
};

void add_common(CLI::App* c, CommonOptions& o) {
  c->add_option("--model", o.model, "gearbox data file (JSON)")->capture_default_str();
  c->add_option("--factors", o.factors, "calibration factors file written by `edrive calibrate`");
  c->add_option("--json", o.json, "write a JSON summary to this file");
  c->add_option("--plots", o.plots, "write pictures (PNG and SVG) into this directory");
  c->add_flag("--quiet", o.quiet, kQuietHelp);
}

std::unique_ptr<gearbox::GearboxBench> make_bench(const CommonOptions& o, const gearbox::GearboxSpec& spec) {
  auto bench = std::make_unique<gearbox::GearboxBench>(spec);
  if (!o.factors.empty())
    for (const auto& [cls, f] : analysis::read_factors(o.factors)) bench->set_class_factor(cls, f);
  return bench;
}

void report_plots(const analysis::PlotResult& p, std::ostream& os) {
  if (!p.ok) os << "  plots: " << p.message << "\n";
}

struct MapOptions {
  CommonOptions common;
  std::vector<double> temps{40, 80};
  std::vector<std::string> modes{"motor", "generator"};
  std::vector<double> torques, speeds;
  std::string out = "map.csv";
};

int run_map(const MapOptions& o, std::ostream& os, WarningLog* outer = nullptr) {
  auto bench = make_bench(o.common, gearbox::read_gearbox_spec(o.common.model));
  analysis::MapGrid grid;
  grid.temperatures_C = o.temps;
  grid.modes.clear();
  for (const auto& m : o.modes) grid.modes.push_back(analysis::power_flow_from_string(m, "--modes"));
  if (!o.torques.empty()) grid.torques_Nm = o.torques;
  if (!o.speeds.empty()) grid.speeds_rpm = o.speeds;
  const auto ops = grid.points();
  const auto t0 = clock_type::now();
  const auto points = bench->solve_all(ops);
  const double wall = std::chrono::duration<double>(clock_type::now() - t0).count();
  int fallbacks = 0;
  for (const auto& p : points) fallbacks += p.used_transient_fallback ? 1 : 0;
  if (!o.common.quiet) {
    analysis::print_map_tables(points, os);
    os << "\n";
    analysis::print_loss_shares(points, os);
  }
  analysis::write_map_csv(points, o.out);
  os << fmt::format("\nmap: {} operating points in {:.3f} s ({:.2f} ms per point){}; CSV: {}\n", points.size(), wall,
                    1e3 * wall / static_cast<double>(std::max<std::size_t>(1, points.size())),
                    fallbacks ? fmt::format(", {} needed the transient fallback", fallbacks) : "", o.out);
  if (!o.common.plots.empty()) {
    auto p1 = analysis::plot_efficiency_maps(points, o.common.plots);
    auto p2 = analysis::plot_loss_shares(points, o.common.plots);
    report_plots(p1, os);
    if (p1.ok && p2.ok) os << "  plots: " << o.common.plots << "/efficiency_*.png|svg, loss_shares.png|svg\n";
  }
  if (!o.common.json.empty()) {
    nlohmann::json j{{"points", points.size()}, {"wall_s", wall}, {"ms_per_point", 1e3 * wall / std::max<std::size_t>(1, points.size())},
                     {"transient_fallbacks", fallbacks}, {"model", o.common.model}, {"csv", o.out},
                     {"warnings", warnings_json(bench->warning_log())}};
    analysis::write_json(j, o.common.json);
  }
  finish_warnings(bench->warning_log(), outer, os);
  return 0;
}

struct CompareOptions {
  CommonOptions common;
  std::string measured = default_measured();
  std::string out = "compare.csv";
  bool allow_outside_rating = false;
};

analysis::Comparison run_comparison(gearbox::GearboxBench& bench, const analysis::MeasuredMap& m) {
  return analysis::compare(m, [&](const analysis::OperatingPoint& op) { return bench.solve(op); });
}

void print_comparison(const analysis::Comparison& c, std::ostream& os) {
  os << analysis::deviation_table(c);
  const auto& worst = c.points[c.max_index].measured.op;
  os << fmt::format("MAPE {:.1f} %, signed mean {:+.1f} %, max |dP| {:.1f} % at {:g} N m / {:g} rpm / {:g} degC ({})\n", c.mape_pct,
                    c.signed_mean_pct, c.max_abs_dev_pct, worst.output_torque_Nm, worst.output_speed_rpm, worst.oil_temp_C,
                    analysis::to_string(worst.mode));
  std::map<std::string, int> dom;
  for (const auto& p : c.points) ++dom[analysis::loss_class_of(p.dominant_class)];
  os << "dominant loss class of the model:";
  for (const auto& [k, n] : dom) os << fmt::format(" {} at {} point(s);", k, n);
  os << "\n";
}

int run_compare(const CompareOptions& o, std::ostream& os, WarningLog* outer = nullptr) {
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(o.common.model);
  WarningLog rows;
  const analysis::MeasuredMap m = read_measured_for(o.measured, spec, o.allow_outside_rating, rows);
  auto bench = make_bench(o.common, spec);
  bench->warning_log().merge(rows);
  const analysis::Comparison c = run_comparison(*bench, m);
  if (!o.common.quiet) print_comparison(c, os);
  analysis::write_comparison_csv(c, o.out);
  os << "comparison CSV: " << o.out << "\n";
  if (!o.common.plots.empty()) report_plots(analysis::plot_deviation_maps(c, o.common.plots, "compare"), os);
  if (!o.common.json.empty()) {
    nlohmann::json j = analysis::comparison_json(c);
    j["warnings"] = warnings_json(bench->warning_log());
    analysis::write_json(j, o.common.json);
  }
  finish_warnings(bench->warning_log(), outer, os);
  return 0;
}

struct CalibrateOptions {
  CommonOptions common;
  std::string measured = default_measured();
  std::string validate;
  std::vector<std::string> classes{"mesh", "churning", "bearings", "seals"};
  std::string factors_out = "factors.json";
  bool allow_outside_rating = false;
};

// The fitted factors with their standard errors and correlations (left out by --quiet).
void print_factor_table(const analysis::CalibrationResult& r, std::ostream& os) {
  os << fmt::format("{:<10}{:>10}{:>12}\n", "class", "factor", "std. error");
  for (std::size_t i = 0; i < r.classes.size(); ++i) os << fmt::format("{:<10}{:>10.3f}{:>12.3f}\n", r.classes[i], r.factors[i], r.standard_errors[i]);
  os << "correlation between factors:\n" << fmt::format("{:<10}", "");
  for (const auto& c : r.classes) os << fmt::format("{:>10}", c);
  os << "\n";
  for (std::size_t i = 0; i < r.classes.size(); ++i) {
    os << fmt::format("{:<10}", r.classes[i]);
    for (std::size_t k = 0; k < r.classes.size(); ++k) os << fmt::format("{:>10.3f}", r.correlation[i][k]);
    os << "\n";
  }
}

int run_calibrate(const CalibrateOptions& o, std::ostream& os, WarningLog* outer = nullptr) {
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(o.common.model);
  WarningLog rows;
  const analysis::MeasuredMap m = read_measured_for(o.measured, spec, o.allow_outside_rating, rows);
  // The validation map is checked before the fit, so a refused row costs no calibration run.
  const std::optional<analysis::MeasuredMap> v =
      o.validate.empty() ? std::nullopt : std::optional(read_measured_for(o.validate, spec, o.allow_outside_rating, rows));
  auto bench = make_bench(o.common, spec);
  bench->warning_log().merge(rows);
  analysis::CalibrationOptions co;
  co.classes = o.classes;
  const auto t0 = clock_type::now();
  const analysis::CalibrationResult r = analysis::calibrate(*bench, m, co);
  const double wall = std::chrono::duration<double>(clock_type::now() - t0).count();
  os << fmt::format("calibration on {} ({} points, {} factors, {} iterations, {:.2f} s)\n", o.measured, m.points.size(),
                    r.classes.size(), r.iterations, wall);
  if (!o.common.quiet) print_factor_table(r, os);
  for (const auto& w : r.warnings) os << "calibration warning: " << w << "\n";
  os << fmt::format("MAPE before {:.1f} %, after {:.1f} % (in sample)\n", r.mape_before_pct, r.mape_after_pct);
  nlohmann::json j = analysis::calibration_json(r);
  j["wall_s"] = wall;
  if (v) {
    const auto after = run_comparison(*bench, *v);
    for (const auto& c : r.classes) bench->set_class_factor(c, 1.0);
    const auto before = run_comparison(*bench, *v);
    os << fmt::format("validation on {} ({} points): MAPE before {:.1f} %, after {:.1f} %\n", o.validate, v->points.size(),
                      before.mape_pct, after.mape_pct);
    j["validation_mape_before_pct"] = before.mape_pct;
    j["validation_mape_after_pct"] = after.mape_pct;
  }
  analysis::write_factors(r.factor_map(), o.factors_out);
  os << "factors written to " << o.factors_out << " (use with: edrive map|compare --factors " << o.factors_out << ")\n";
  if (!o.common.plots.empty()) {
    report_plots(analysis::plot_deviation_maps(r.before, o.common.plots, "calibrate_before"), os);
    analysis::plot_deviation_maps(r.after, o.common.plots, "calibrate_after");
  }
  if (!o.common.json.empty()) {
    j["warnings"] = warnings_json(bench->warning_log());
    analysis::write_json(j, o.common.json);
  }
  finish_warnings(bench->warning_log(), outer, os);
  return 0;
}

int run_demo(const std::string& dir, std::ostream& os) {
  std::filesystem::create_directories(dir);
  os << "edrive demo: the eRAD2450 gearbox on its test bench (docs/case-study-erad2450.md)\n";
  os << "==========================================================================\n";
  MapOptions mo;
  mo.common.plots = dir + "/plots";
  mo.common.json = dir + "/map.json";
  mo.common.quiet = false;
  mo.out = dir + "/map.csv";
  WarningLog warnings;  // of all five runs, shown once at the end
  std::ostringstream map_log;
  run_map(mo, map_log, &warnings);
  os << map_log.str();

  os << "\n-- comparison with the measured 40 degC map (" << default_measured() << ")\n";
  CompareOptions co;
  co.common.plots = dir + "/plots";
  co.common.json = dir + "/compare.json";
  co.out = dir + "/compare.csv";
  run_compare(co, os, &warnings);

  os << "\n-- calibration of the loss-class factors on the same measurement\n";
  CalibrateOptions ca;
  ca.common.plots = dir + "/plots";
  ca.common.json = dir + "/calibrate.json";
  ca.factors_out = dir + "/factors.json";
  run_calibrate(ca, os, &warnings);
  os << "\n-- thermal bench run: the bundled 3400 s warm-up programme (docs/thermal.md)\n";
  ThermalCommandOptions th;
  th.model = default_model();
  th.out = dir + "/thermal_traces.csv";
  th.json = dir + "/thermal.json";
  th.plots = dir + "/plots";
  run_thermal(th, os, &warnings);
  os << "\n-- the full vehicle: the eRAD2450 SUV on the WLTC class 3b (docs/vehicle.md)\n";
  CycleCommandOptions cy;
  cy.model = default_model();
  cy.cycle = "wltc";
  cy.out = dir + "/wltc_traces.csv";
  cy.classification = dir + "/wltc_classification.csv";
  cy.json = dir + "/wltc.json";
  cy.plots = dir + "/plots";
  run_cycle(cy, os, &warnings);
  if (!warnings.entries().empty()) os << "\n-- warnings of the five runs\n";
  print_warnings(warnings, os);
  os << "\nFiles: " << dir << "/map.csv (loss map with breakdown), compare.csv, calibrate.json, factors.json, thermal_traces.csv,\n"
        "thermal.json, wltc_traces.csv, wltc_classification.csv, wltc.json, plots/*.png|svg\n";
  os << "Constant factors fitted and judged on the same 34 points say little about physics. Which physical effect is\n"
        "missing, validated out of sample: `build/edrive diagnose --apply out/erad2450_diagnosed.json` (docs/diagnosis.md).\n";
  return 0;
}

}  // namespace

void add_bench_commands(CLI::App& app, CommandTable& table) {
  auto map_opts = std::make_shared<MapOptions>();
  auto* map = app.add_subcommand("map", "loss and efficiency map of a gearbox on its test bench (steady states)");
  add_common(map, map_opts->common);
  map->add_option("--temps", map_opts->temps, "oil temperatures [degC]")->delimiter(',')->capture_default_str();
  map->add_option("--modes", map_opts->modes, "motor and/or generator")->delimiter(',')->capture_default_str();
  map->add_option("--torques", map_opts->torques, "output torques [N m] (default: the bench grid)")->delimiter(',');
  map->add_option("--speeds", map_opts->speeds, "output speeds [rpm] (default: the bench grid)")->delimiter(',');
  map->add_option("--out", map_opts->out, "long-format CSV output")->capture_default_str();

  auto cmp_opts = std::make_shared<CompareOptions>();
  auto* cmp = app.add_subcommand("compare", "model versus a measured loss map: deviations dP, MAPE, dominant loss classes");
  add_common(cmp, cmp_opts->common);
  cmp->add_option("--measured", cmp_opts->measured, "measured map (CSV)")->capture_default_str();
  cmp->add_option("--out", cmp_opts->out, "per-point CSV output")->capture_default_str();
  cmp->add_flag("--allow-outside-rating", cmp_opts->allow_outside_rating, kAllowOutsideRatingHelp);

  auto cal_opts = std::make_shared<CalibrateOptions>();
  auto* cal = app.add_subcommand("calibrate", "fit multiplicative factors per loss class to a measured map");
  add_common(cal, cal_opts->common);
  cal->add_option("--measured", cal_opts->measured, "measured map used for the fit")->capture_default_str();
  cal->add_option("--validate", cal_opts->validate, "measured map not used for the fit (out-of-sample MAPE)");
  cal->add_option("--classes", cal_opts->classes, "loss classes to fit")->delimiter(',')->capture_default_str();
  cal->add_option("--factors-out", cal_opts->factors_out, "where to write the fitted factors")->capture_default_str();
  cal->add_flag("--allow-outside-rating", cal_opts->allow_outside_rating, kAllowOutsideRatingHelp);

  auto demo_dir = std::make_shared<std::string>("out");
  auto* demo = app.add_subcommand("demo", "the bundled eRAD2450 case study: map, comparison, calibration, thermal run, WLTC");
  demo->add_option("--out-dir", *demo_dir, "directory for the demo's files")->capture_default_str();

  table.add_with_quiet(map, [map_opts](std::ostream& os) { return run_map(*map_opts, os); });
  table.add_with_quiet(cmp, [cmp_opts](std::ostream& os) { return run_compare(*cmp_opts, os); });
  table.add_with_quiet(cal, [cal_opts](std::ostream& os) { return run_calibrate(*cal_opts, os); });
  table.add(demo, [demo_dir](std::ostream& os) { return run_demo(*demo_dir, os); });
}

}  // namespace edrive::cli
