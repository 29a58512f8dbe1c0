#include "models/cli/identify_command.h"
#include "models/cli/warning_report.h"
#include "models/cli/cli_common.h"
#include "models/cli/shared_options.h"

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/analysis/map_io.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/synthetic_run.h"
#include "models/thermal/thermal_identification.h"

namespace edrive::cli {

namespace {

std::vector<thermal::FitParameter> parse_params(const std::string& spec) {
  if (spec == "alpha" || spec == "alpha+mass") return thermal::fit_parameter_set(spec);
  std::vector<thermal::FitParameter> out;
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t c = spec.find(',', pos);
    const std::string name = spec.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
    if (name.empty()) throw InputError(fmt::format("--params: empty parameter name in '{}'", spec));
    out.push_back({name, {}, {}, {}});
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  return out;
}

nlohmann::json deviation_json(const thermal::RunDeviation& d) {
  return {{"run", d.source},   {"samples", d.samples}, {"mean_C", d.mean_C},   {"std_C", d.std_C},
          {"max_abs_C", d.max_abs_C}, {"rms_C", d.rms_C}, {"lag1_autocorrelation", d.lag1_autocorrelation},
          {"start_temp_C", d.start_temp_C}};
}

}  // namespace

int run_identify(const IdentifyCommandOptions& o, std::ostream& os) {
  if (o.runs.empty()) throw InputError("identify: --runs needs at least one bench run CSV");
  const std::string model_path = o.model.empty() ? default_model() : o.model;
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(model_path);
  std::vector<thermal::BenchRun> runs;
  for (const auto& path : o.runs) runs.push_back(thermal::read_bench_run(path));
  thermal::IdentificationOptions opt;
  opt.params = parse_params(o.params);
  if (!o.start.empty()) {
    if (o.start.size() != opt.params.size())
      throw InputError(fmt::format("--start: {} values for {} parameters", o.start.size(), opt.params.size()));
    for (std::size_t j = 0; j < o.start.size(); ++j) opt.params[j].start = o.start[j];
  }
  opt.seed = o.seed;
  opt.starts = o.starts;
  opt.sigma_C = o.sigma_C;
  opt.bench.ambient_C = o.ambient_C;

  os << fmt::format("model {}; runs: {}\n", model_path, fmt::join(o.runs, ", "));
  const thermal::IdentificationResult r = thermal::identify(spec, runs, opt);
  os << thermal::format_identification(r);
  std::vector<thermal::ValidationFold> folds;
  if (o.validate && runs.size() >= 2) {
    folds = thermal::leave_one_run_out(spec, runs, opt);
    os << thermal::format_validation(folds, opt.sigma_C);
  } else if (runs.size() < 2) {
    os << "  (one run: no leave-one-run-out validation; give a second run with --runs A.csv,B.csv)\n";
  }

  if (!o.json.empty()) {
    nlohmann::json j;
    j["model"] = model_path;
    j["runs"] = o.runs;
    j["samples"] = r.n;
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& e : r.params)
      ps.push_back({{"name", e.name}, {"start", e.start}, {"value", e.value}, {"se", e.se}, {"se_autocorrelation", e.se_ac},
                    {"relative_se", e.relative_se_ac}, {"lower", e.lower}, {"upper", e.upper}, {"on_bound", e.on_bound}});
    j["parameters"] = ps;
    j["correlation"] = r.correlation;
    j["collinearity"] = {{"index", r.collinearity_index}, {"verdict", r.collinearity_verdict}};
    j["identifiability"] = r.identifiability;
    j["residuals"] = {{"std_C", r.residual_std_C}, {"lag1_autocorrelation", r.lag1_autocorrelation}, {"n_eff", r.n_eff},
                      {"se_inflation", r.se_inflation}, {"chi2", r.rss}};
    nlohmann::json fitted = nlohmann::json::array();
    for (const auto& d : r.runs) fitted.push_back(deviation_json(d));
    j["fitted_runs"] = fitted;
    nlohmann::json st = nlohmann::json::array();
    for (const auto& s : r.starts)
      st.push_back({{"start", s.start}, {"final", s.final}, {"chi2", 2.0 * s.cost}, {"iterations", s.iterations}, {"usable", s.usable}});
    j["starts"] = st;
    j["best_start"] = r.best_start;
    nlohmann::json fj = nlohmann::json::array();
    for (const auto& f : folds) {
      nlohmann::json vals = nlohmann::json::object();
      for (const auto& [name, v] : f.values) vals[name] = v;
      fj.push_back({{"held_out", f.held_out}, {"values", vals}, {"se_autocorrelation", f.se_ac},
                    {"collinearity_index", f.collinearity_index}, {"fit", deviation_json(f.fit)},
                    {"validation", deviation_json(f.validation)}});
    }
    j["leave_one_run_out"] = fj;
    j["identification_warnings"] = r.warnings;
    j["warnings"] = warnings_json(r.model_warnings);
    j["simulations"] = r.simulations;
    j["sensitivity_simulations"] = r.sensitivity_simulations;
    j["wall_s"] = r.wall_s;
    analysis::write_json(j, o.json);
    os << "  summary: " << o.json << "\n";
  }
  print_warnings(r.model_warnings, os);
  return 0;
}

int run_synthesize_run(const SynthesizeRunOptions& o, std::ostream& os) {
  if (o.out.empty()) throw InputError("synthesize-run: --out FILE is required");
  const std::string model_path = o.model.empty() ? default_model() : o.model;
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(model_path);
  thermal::ProgrammeOptions prog;
  prog.torque_scale = o.torque_scale;
  prog.speed_scale = o.speed_scale;
  prog.ambient_C = o.ambient_C;
  prog.cycles = o.cycles;
  thermal::SyntheticRunOptions so;
  so.noise_sigma_C = o.noise_C;
  so.seed = o.seed;
  if (!o.alpha.empty()) {
    if (o.alpha.size() != 3) throw InputError(fmt::format("--alpha: 3 values expected (steel->oil, oil->housing, housing->ambient), got {}", o.alpha.size()));
    const auto names = thermal::fit_parameter_set("alpha");
    for (std::size_t j = 0; j < 3; ++j) so.true_params.push_back({names[j].name, o.alpha[j]});
  }
  const thermal::SyntheticRun s = thermal::synthesize_run(spec, prog, so);
  thermal::write_bench_run(s.run, o.out);
  os << fmt::format("synthetic run written to {}: {:.0f} s, {} samples, oil {:.1f} -> {:.1f} degC, noise {:g} K (seed {})\n", o.out,
                    s.run.duration_s(), s.run.time_s.size(), s.exact_oil_C.front(), s.exact_oil_C.back(), o.noise_C, o.seed);
  if (!o.json.empty()) {
    nlohmann::json truth = nlohmann::json::object();
    for (const auto& [name, value] : so.true_params) truth[name] = value;
    analysis::write_json({{"command", "synthesize-run"}, {"model", model_path}, {"out", o.out}, {"duration_s", s.run.duration_s()},
                          {"samples", s.run.time_s.size()}, {"oil_start_C", s.exact_oil_C.front()}, {"oil_end_C", s.exact_oil_C.back()},
                          {"noise_K", o.noise_C}, {"seed", o.seed}, {"true_params", truth}},
                         o.json);
  }
  return 0;
}

void add_identify_commands(CLI::App& app, CommandTable& table) {
  auto io = std::make_shared<IdentifyCommandOptions>();
  io->model = default_model();
  auto* id = app.add_subcommand("identify", "fit the thermal network's heat-transfer coefficients (optionally the heat capacities) "
                                            "to measured bench runs, with uncertainties, collinearity and leave-one-run-out validation");
  id->add_option("--runs", io->runs, "bench run CSVs with a measured oil_temp_C column (comma-separated)")->required()->delimiter(',');
  id->add_option("--model", io->model, "gearbox data file with a \"thermal\" section")->capture_default_str();
  id->add_option("--params", io->params, "alpha | alpha+mass | comma-separated parameter names")->capture_default_str();
  id->add_option("--start", io->start, "start values, in the order of the parameters (comma-separated)")->delimiter(',');
  id->add_option("--seed", io->seed, "seed of the further starts")->capture_default_str();
  id->add_option("--starts", io->starts, "number of starts (multi-start)")->capture_default_str()->check(CLI::Range(1, 1000));
  id->add_option("--noise-K", io->sigma_C, std::string(kNoiseKHelp) + " (residual scale)")->capture_default_str()->check(CLI::PositiveNumber);
  add_deprecated_alias(id, "--sigma", "--noise-K", io->sigma_C, CLI::PositiveNumber);
  id->add_option("--ambient", io->ambient_C, "ambient [degC] for runs without an ambient_C column")->capture_default_str();
  id->add_flag("!--no-validate", io->validate, "skip the leave-one-run-out validation");
  id->add_option("--json", io->json, "write a JSON summary");

  auto so = std::make_shared<SynthesizeRunOptions>();
  so->model = default_model();
  auto* sr = app.add_subcommand("synthesize-run", "a synthetic measured bench run: the bundled programme simulated with known "
                                                  "coefficients plus seeded Gaussian noise on the oil temperature");
  sr->add_option("--out", so->out, "CSV file")->required();
  sr->add_option("--json", so->json, "write a JSON summary");
  sr->add_option("--model", so->model, "gearbox data file")->capture_default_str();
  sr->add_option("--torque-scale", so->torque_scale, "scale on every input torque")->capture_default_str();
  sr->add_option("--speed-scale", so->speed_scale, "scale on every speed")->capture_default_str();
  sr->add_option("--ambient", so->ambient_C, "ambient temperature [degC]")->capture_default_str();
  sr->add_option("--cycles", so->cycles, "number of 1700 s cycles")->capture_default_str()->check(CLI::PositiveNumber);
  sr->add_option("--noise-K", so->noise_C, kNoiseKHelp)->capture_default_str()->check(CLI::NonNegativeNumber);
  add_deprecated_alias(sr, "--noise", "--noise-K", so->noise_C, CLI::NonNegativeNumber);
  sr->add_option("--seed", so->seed, "noise seed")->capture_default_str();
  sr->add_option("--alpha", so->alpha, "true steel->oil, oil->housing, housing->ambient coefficients [W/(m2 K)]")->delimiter(',');

  table.add(id, [io](std::ostream& os) { return run_identify(*io, os); });
  table.add(sr, [so](std::ostream& os) { return run_synthesize_run(*so, os); });
}

}  // namespace edrive::cli
