#include "models/cli/diagnose_command.h"
#include "models/cli/warning_report.h"
#include "models/cli/cli_common.h"
#include "models/cli/measured_input.h"
#include "models/cli/shared_options.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "lib/units.h"
#include "models/analysis/compare.h"
#include "models/analysis/map_io.h"
#include "models/analysis/plots.h"
#include "models/thermal/bench_run.h"
#include "models/thermal/thermal_diagnosis.h"
#include "models/diagnose/applied_effects.h"
#include "models/diagnose/gearbox_diagnosis.h"
#include "models/diagnose/synthetic_measurement.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::cli {

namespace {

struct DiagnoseOptions {
  std::string model = default_model();
  std::string measured = default_measured();
  std::string json, apply, plots, out;  // out: the per-point CSV
  std::vector<std::string> runs;  // temperature runs: the time-series diagnosis
  double sigma_K = 0.5;
  std::vector<std::string> effects;  // time series: candidate ids (default: thermal::default_time_series_effects() of the model)
  unsigned seed = 1;
  int folds = 5, bootstrap = 200;
  bool no_refit = false;
  int nonlinear_trials = 0;
  bool profile = true;
  bool allow_outside_rating = false;
  diagnose::NoiseModel noise;
};

// Fills in sigma from the noise model where the file has none; returns how many points were filled.
int apply_noise_model(analysis::MeasuredMap& m, const diagnose::NoiseModel& noise, double ratio) {
  int filled = 0;
  for (auto& p : m.points) {
    if (p.sigma_W) continue;
    const double w_out = units::rpm_to_rad_s(p.op.output_speed_rpm);
    p.sigma_W = noise.sigma_W(p.loss_W, w_out * ratio, w_out);
    ++filled;
  }
  return filled;
}

analysis::Comparison as_comparison(const analysis::MeasuredMap& m, const std::vector<double>& dP) {
  analysis::Comparison c;
  double s = 0.0, sa = 0.0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    analysis::PointDeviation d;
    d.measured = m.points[i];
    d.deviation_pct = dP[i];
    s += dP[i];
    sa += std::abs(dP[i]);
    if (std::abs(dP[i]) > c.max_abs_dev_pct) { c.max_abs_dev_pct = std::abs(dP[i]); c.max_index = i; }
    c.points.push_back(d);
  }
  c.mape_pct = sa / static_cast<double>(std::max<std::size_t>(1, dP.size()));
  c.signed_mean_pct = s / static_cast<double>(std::max<std::size_t>(1, dP.size()));
  return c;
}

// Writes a copy of the data file with the accepted effects switched on ("effects": {id: beta}), the user's text
// otherwise unchanged.
void write_applied(const std::string& model_path, const std::string& out, const diagnose::Report& r) {
  std::vector<std::pair<std::string, double>> betas;
  for (const auto& s : r.selected) betas.emplace_back(r.effects[static_cast<std::size_t>(s.effect)].id, s.beta);
  diagnose::write_applied_effects(model_path, out, betas);
}

// `edrive diagnose --runs A.csv,B.csv`: the diagnosis on bench temperature runs (docs/thermal.md).
int run_time_series_diagnosis(const DiagnoseOptions& o, std::ostream& os) {
  const auto t0 = std::chrono::steady_clock::now();
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(o.model);
  std::vector<thermal::BenchRun> runs;
  for (const auto& path : o.runs) runs.push_back(thermal::read_bench_run(path));
  thermal::TimeSeriesOptions to;
  to.sigma_K = o.sigma_K;
  if (!o.effects.empty()) to.effects = o.effects;
  const thermal::TimeSeriesReport r = thermal::diagnose_runs(spec, runs, to);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  os << fmt::format("edrive diagnose: {} temperature run(s) against {}\n", runs.size(), o.model);
  os << r.text << fmt::format("(wall time {:.2f} s)\n", wall);
  if (!o.json.empty()) {
    nlohmann::json j;
    j["runs"] = o.runs;
    j["sigma_K"] = r.sigma_K;
    j["rms_before_K"] = r.rms_before_K;
    j["rms_after_K"] = r.rms_after_K;
    j["cv_rms_before_K"] = r.cv_rms_before_K;
    j["cv_rms_after_K"] = r.cv_rms_after_K;
    j["lag1_autocorrelation_before"] = r.rho1_before;
    nlohmann::json acc = nlohmann::json::array();
    for (const auto& a : r.accepted)
      acc.push_back({{"id", a.id}, {"beta", a.beta}, {"se", a.se}, {"cv_rms_before_K", a.cv_rms_before_K}, {"cv_rms_after_K", a.cv_rms_after_K},
                     {"delta_bic", a.delta_bic}});
    j["accepted"] = acc;
    nlohmann::json scr = nlohmann::json::array();
    for (const auto& sc : r.screening)
      scr.push_back({{"rank", sc.rank}, {"id", sc.id}, {"beta", sc.beta}, {"se", sc.se}, {"rms_K", sc.rms_K}, {"cv_rms_K", sc.cv_rms_K},
                     {"explained_share", sc.explained_share}, {"delta_bic", sc.delta_bic}, {"plausible", sc.plausible}, {"n_eff", sc.n_eff}});
    j["screening"] = scr;
    j["confounded_groups"] = r.confounded_groups;
    j["unexplained"] = r.unexplained;
    j["heat_transfer_only"] = {{"params", r.heat_transfer_only.params}, {"nominal", r.heat_transfer_only.nominal},
                               {"fitted", r.heat_transfer_only.fitted}, {"rms_K", r.heat_transfer_only.rms_K},
                               {"reaches_noise_floor", r.heat_transfer_only.reaches_noise_floor}};
    j["wall_s"] = wall;
    analysis::write_json(j, o.json);
  }
  return 0;
}

int run_diagnose(const DiagnoseOptions& o, std::ostream& os) {
  if (!o.runs.empty()) return run_time_series_diagnosis(o, os);
  const auto t0 = std::chrono::steady_clock::now();
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(o.model);
  WarningLog rows;
  analysis::MeasuredMap m = read_measured_for(o.measured, spec, o.allow_outside_rating, rows);
  gearbox::GearboxBench bench(spec);
  bench.warning_log().merge(rows);
  const int filled = apply_noise_model(m, o.noise, bench.ratio());
  diagnose::Options opt;
  opt.seed = o.seed;
  opt.folds = o.folds;
  opt.bootstrap = o.bootstrap;
  opt.nonlinear_trials = o.nonlinear_trials;
  opt.profile = o.profile;
  auto in = diagnose::map_diagnosis_input(bench, spec.lubricants.at(spec.oil), m, opt, !o.no_refit);
  const diagnose::Report r = diagnose::diagnose(in.input);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  os << fmt::format("edrive diagnose: {} ({} points) against {}\n", o.measured, m.points.size(), o.model);
  if (filled > 0)
    os << fmt::format("noise model (no sigma in the file, {} points): sigma = sqrt(({:.3g} P)^2 + ({:.3g} N m w_in)^2 + ({:.3g} N m w_out)^2)\n",
                      filled, o.noise.relative, o.noise.input_flange_N_m, o.noise.output_flange_N_m);
  os << diagnose::to_text(r);
  os << fmt::format("(wall time {:.2f} s)\n", wall);
  if (!o.apply.empty()) {
    write_applied(o.model, o.apply, r);
    os << fmt::format("accepted effects written into {} (use: edrive map|compare --model {})\n", o.apply, o.apply);
  }
  if (!o.plots.empty()) {
    analysis::plot_deviation_maps(as_comparison(m, r.dP_pct), o.plots, "diagnose_before");
    auto p = analysis::plot_deviation_maps(as_comparison(m, r.dP_after_pct), o.plots, "diagnose_after");
    // Residual vs feature (diagnosis.md "The report"): the features the rank correlations are computed on.
    const std::string dat = o.plots + "/diagnose_residuals.dat";
    {
      std::ofstream f(dat);
      f << "# ln_n ln_T oil_temp_C viscosity_mm2_s output_power_kW acquisition_order z_before z_after\n";
      for (std::size_t i = 0; i < r.obs.size(); ++i) {
        const auto& ob = r.obs[i];
        f << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {} {:.6g} {:.6g}\n", std::log(ob.output_speed_rpm),
                         std::log(std::max(ob.output_torque_Nm, 1e-9)), ob.oil_temp_C, ob.viscosity_mm2_s,
                         ob.output_power_W / 1e3, ob.acquisition_order >= 0 ? ob.acquisition_order : static_cast<int>(i), r.z[i],
                         r.z_after[i]);
      }
    }
    analysis::plot_residuals_vs_features(dat, {{1, "ln(output speed / rpm)"}, {2, "ln(output torque / N m)"}, {3, "oil temperature [degC]"},
                                               {4, "viscosity [mm2/s]"}, {5, "output power [kW]"}, {6, "acquisition order"}},
                                         7, 8, o.plots, "diagnose_residuals_vs_features",
                                         "Weighted residual before and after the accepted effects");
    if (!p.ok) os << "plots: " << p.message << "\n";
    else os << "plots: " << o.plots << "/diagnose_before_*.png, diagnose_after_*.png, diagnose_residuals_vs_features.png\n";
  }
  if (!o.out.empty()) {
    std::ofstream f(o.out + ".part");
    f << "output_torque_Nm,output_speed_rpm,oil_temp_C,mode,measured_W,sigma_W,model_W,dP_before_pct,z_before,dP_after_pct,z_after\n";
    for (std::size_t i = 0; i < r.obs.size(); ++i) {
      const auto& ob = r.obs[i];
      f << fmt::format("{:g},{:g},{:g},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}\n", ob.output_torque_Nm, ob.output_speed_rpm,
                       ob.oil_temp_C, ob.mode == 0 ? "motor" : "generator", ob.measured_W, ob.sigma_W, ob.model_W, r.dP_pct[i], r.z[i],
                       r.dP_after_pct[i], r.z_after[i]);
    }
    f.close();
    std::filesystem::rename(o.out + ".part", o.out);
  }
  if (!o.json.empty()) {
    nlohmann::json j = diagnose::to_json(r);
    j["wall_s"] = wall;
    j["warnings"] = warnings_json(bench.warning_log());
    analysis::write_json(j, o.json);
  }
  print_warnings(bench.warning_log(), os);
  return 0;
}

struct SynthOptions {
  std::string model = default_model();
  std::string out = "synthetic.csv";
  std::string json;                  // summary: what was hidden, the grid, the noise, the warnings
  std::vector<std::string> effects;  // id=beta
  std::vector<double> temps{40, 80};
  double drop = 0.10;
  unsigned seed = 1;
  std::vector<double> bump;  // speed_rpm, temp_C, amplitude
  diagnose::NoiseModel noise;
};

nlohmann::json synthesize_json(const SynthOptions& o, const diagnose::SyntheticOptions& so, const analysis::MeasuredMap& m,
                               const WarningLog& warnings) {
  nlohmann::json hidden = nlohmann::json::object();
  for (const auto& [id, beta] : so.hidden) hidden[id] = beta;
  nlohmann::json j{{"command", "synthesize"}, {"model", o.model}, {"out", o.out}, {"points", m.points.size()},
                   {"seed", o.seed}, {"temperatures_C", o.temps}, {"drop_fraction", o.drop}, {"hidden_effects", hidden},
                   {"noise", {{"relative", o.noise.relative}, {"input_flange_N_m", o.noise.input_flange_N_m},
                              {"output_flange_N_m", o.noise.output_flange_N_m}}}};
  if (so.bump.on) j["bump"] = {{"speed_rpm", o.bump[0]}, {"temp_C", o.bump[1]}, {"amplitude", o.bump[2]}};
  j["warnings"] = warnings_json(warnings);
  return j;
}

int run_synthesize(const SynthOptions& o, std::ostream& os) {
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(o.model);
  gearbox::GearboxBench bench(spec);
  diagnose::SyntheticOptions so;
  so.grid.temperatures_C = o.temps;
  so.drop_fraction = o.drop;
  so.seed = o.seed;
  so.noise = o.noise;
  for (const auto& e : o.effects) so.hidden.push_back(parse_name_value(e, "--effect", "beta"));
  if (!o.bump.empty()) {
    if (o.bump.size() != 3) throw InputError("--bump needs speed_rpm,temp_C,amplitude");
    so.bump = {true, o.bump[0], 0.25, o.bump[1], o.bump[2]};
  }
  const analysis::MeasuredMap m = diagnose::synthetic_measurement(bench, so);
  const std::string tmp = o.out + ".part";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(o.out + ": cannot open for writing");
    f << "output_torque_Nm,output_speed_rpm,oil_temp_C,mode,loss_W,sigma_W\n";
    for (const auto& p : m.points)
      f << fmt::format("{:g},{:g},{:g},{},{:.4f},{:.4f}\n", p.op.output_torque_Nm, p.op.output_speed_rpm, p.op.oil_temp_C,
                       analysis::to_string(p.op.mode), p.loss_W, *p.sigma_W);
  }
  std::filesystem::rename(tmp, o.out);
  os << fmt::format("synthetic measurement: {} points (seed {}) written to {}\n", m.points.size(), o.seed, o.out);
  if (!o.json.empty()) analysis::write_json(synthesize_json(o, so, m, bench.warning_log()), o.json);
  print_warnings(bench.warning_log(), os);
  return 0;
}

void add_noise_options(CLI::App* c, diagnose::NoiseModel& n) {
  c->add_option("--noise-relative", n.relative, "relative part r of the noise model")->capture_default_str();
  c->add_option("--flange-in", n.input_flange_N_m, "input torque flange accuracy [N m]")->capture_default_str();
  c->add_option("--flange-out", n.output_flange_N_m, "output torque flange accuracy [N m]")->capture_default_str();
}

}  // namespace

void add_diagnose_commands(CLI::App& app, CommandTable& table) {
  auto d = std::make_shared<DiagnoseOptions>();
  auto* diag = app.add_subcommand("diagnose", "which physical effect is missing: screening, selection, confounding, refit");
  diag->add_option("--measured", d->measured, "measured map (CSV; sigma_W column optional)")->capture_default_str();
  diag->add_option("--model", d->model, "gearbox data file")->capture_default_str();
  diag->add_option("--runs", d->runs, "bench temperature runs with a measured oil_temp_C column: the time-series diagnosis")
      ->delimiter(',');
  diag->add_option("--noise-K", d->sigma_K, std::string("time series: ") + kNoiseKHelp)->capture_default_str();
  add_deprecated_alias(diag, "--sigma-K", "--noise-K", d->sigma_K);
  diag->add_option("--effect", d->effects, "time series: candidate effect ID (repeatable or comma-separated; default: loss "
                                           "and thermal catalogue)")->delimiter(',');
  add_deprecated_alias(diag, "--effects", "--effect", d->effects)->delimiter(',');
  diag->add_option("--seed", d->seed, "seed of folds and bootstrap")->capture_default_str();
  diag->add_option("--folds", d->folds, "cross-validation folds")->capture_default_str();
  diag->add_option("--bootstrap", d->bootstrap, "bootstrap resamples")->capture_default_str();
  diag->add_flag("--no-refit", d->no_refit, "linear path only: no re-solves of the model (fast screening)");
  diag->add_option("--nonlinear-trials", d->nonlinear_trials, "best candidates per step re-judged by a nonlinear refit")->capture_default_str();
  diag->add_flag("!--no-profile", d->profile, "intervals as beta +- 1.96 SE instead of profile likelihood");
  diag->add_option("--json", d->json, "JSON report");
  diag->add_option("--out", d->out, "per-point CSV before/after");
  add_deprecated_alias(diag, "--csv", "--out", d->out);
  diag->add_option("--plots", d->plots, "directory for deviation maps before/after");
  diag->add_option("--apply", d->apply, "write a copy of the data file with the accepted effects switched on");
  diag->add_flag("--allow-outside-rating", d->allow_outside_rating, kAllowOutsideRatingHelp);
  add_noise_options(diag, d->noise);

  auto s = std::make_shared<SynthOptions>();
  auto* syn = app.add_subcommand("synthesize", "synthetic measured map with hidden effects and seeded noise");
  syn->add_option("--model", s->model, "gearbox data file")->capture_default_str();
  syn->add_option("--out", s->out, "CSV output")->capture_default_str();
  syn->add_option("--json", s->json, "write a JSON summary");
  syn->add_option("--effect", s->effects, "hidden effect ID=VALUE, VALUE its beta (repeatable or comma-separated)")->delimiter(',');
  syn->add_option("--temps", s->temps, "oil temperatures")->delimiter(',')->capture_default_str();
  syn->add_option("--drop", s->drop, "share of cells dropped at random")->capture_default_str();
  syn->add_option("--seed", s->seed, "seed")->capture_default_str();
  syn->add_option("--bump", s->bump, "uncatalogued localised loss: speed_rpm,temp_C,amplitude")->delimiter(',');
  add_noise_options(syn, s->noise);

  table.add(diag, [d](std::ostream& os) { return run_diagnose(*d, os); });
  table.add(syn, [s](std::ostream& os) { return run_synthesize(*s, os); });
}

}  // namespace edrive::cli
