// Identification of the thermal network's heat-transfer coefficients from bench runs (issue 6 item 3):
// synthetic runs with known alpha = (320, 30, 300) W/(m2 K) and 0.5 K noise, recovery within the reported
// (autocorrelation-aware) uncertainties, the sensitivity gradient, leave-one-run-out validation, the
// collinearity verdict, bad input.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/synthetic_run.h"
#include "models/thermal/thermal_identification.h"
#include "tests/test_support.h"

namespace edrive::thermal {
namespace {

// The coefficients in the path order of fit_parameter_set("alpha") (steel -> oil, oil -> housing, housing ->
// ambient): alpha = (320, 30, 300) W/(m2 K) of the issue are steel -> oil 320, housing -> ambient 30 and
// oil -> housing 300 (the data file's values); the start (200, 50, 150) maps the same way.
const std::array<double, 3> kTrueAlpha{320.0, 300.0, 30.0};
const std::array<double, 3> kStartAlpha{200.0, 150.0, 50.0};
constexpr double kSigma = 0.5;

using test::expect_error;

const gearbox::GearboxSpec& erad2450() {
  static const gearbox::GearboxSpec spec =
      gearbox::read_gearbox_spec(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json");
  return spec;
}

SyntheticRunOptions truth(unsigned seed) {
  SyntheticRunOptions o;
  const auto names = fit_parameter_set("alpha");
  for (std::size_t j = 0; j < 3; ++j) o.true_params.push_back({names[j].name, kTrueAlpha[j]});
  o.noise_sigma_C = kSigma;
  o.seed = seed;
  return o;
}

// Run A: the bundled programme; run B (held out): a lighter variant at a warmer ambient, other noise.
const BenchRun& run_a() {
  static const BenchRun r = synthesize_run(erad2450(), ProgrammeOptions{}, truth(11)).run;
  return r;
}
const BenchRun& run_b() {
  static const BenchRun r = [] {
    ProgrammeOptions p;
    p.torque_scale = 0.8;
    p.ambient_C = 20.0;
    return synthesize_run(erad2450(), p, truth(12)).run;
  }();
  return r;
}

IdentificationOptions fit_options() {
  IdentificationOptions o;
  o.params = fit_parameter_set("alpha");
  for (std::size_t j = 0; j < 3; ++j) o.params[j].start = kStartAlpha[j];
  o.sigma_C = kSigma;
  o.starts = 1;
  return o;
}

// Leave one run out with run B held out: the fit on run A alone (shared by the recovery, the validation and the
// collinearity tests: one fit, ~10 s) and B's deviation.
struct HeldOut {
  ValidationFold fold;
  double wall_s = 0.0;
};
const HeldOut& held_out_b() {
  static const HeldOut h = [] {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<ValidationFold> folds = leave_one_run_out(erad2450(), {run_a(), run_b()}, fit_options(), {1});
    EXPECT_EQ(folds.size(), 1u);
    return HeldOut{folds.at(0), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  }();
  return h;
}
const IdentificationResult& fit_a() { return held_out_b().fold.result; }

TEST(ThermalIdentification, SyntheticRunIsTheSimulationPlusSeededNoise) {
  const SyntheticRun s = synthesize_run(erad2450(), ProgrammeOptions{}, truth(11));
  ASSERT_EQ(s.run.oil_temp_C.size(), s.run.time_s.size());
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < s.run.time_s.size(); ++i) {
    const double e = s.run.oil_temp_C[i] - s.exact_oil_C[i];
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(s.run.time_s.size());
  EXPECT_NEAR(sum / n, 0.0, 4.0 * kSigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), kSigma, 0.05 * kSigma);
  EXPECT_NEAR(s.exact_oil_C.front(), 15.0, 1e-9);  // soaked at the ambient
  // The same seed gives the same run.
  EXPECT_EQ(s.run.oil_temp_C, run_a().oil_temp_C);
  std::printf("[identify] synthetic run: oil %.1f -> %.1f degC, %zu samples, wall %.2f s\n", s.exact_oil_C.front(),
              s.exact_oil_C.back(), s.run.time_s.size(), s.wall_s);
}

TEST(ThermalIdentification, RecoversKnownCoefficientsWithinTheirUncertainties) {
  const IdentificationResult& r = fit_a();
  std::printf("%s", format_identification(r).c_str());
  ASSERT_EQ(r.params.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& e = r.params[j];
    std::printf("[identify] %-40s true %6.1f  fitted %8.2f +- %6.2f (SE %6.2f, autocorrelation-aware %6.2f)  %+.2f SE\n",
                e.name.c_str(), kTrueAlpha[j], e.value, e.se_ac, e.se, e.se_ac, (e.value - kTrueAlpha[j]) / e.se_ac);
    EXPECT_GT(e.se_ac, 0.0);
    EXPECT_GE(e.se_ac, e.se);
    EXPECT_LT(std::abs(e.value - kTrueAlpha[j]), 2.0 * e.se_ac) << e.name;
    EXPECT_FALSE(e.on_bound) << e.name;
  }
  // The residuals are the noise: std ~ sigma, nearly white.
  EXPECT_NEAR(r.residual_std_C, kSigma, 0.1 * kSigma);
  EXPECT_LT(std::abs(r.lag1_autocorrelation), 0.2);
  EXPECT_GT(r.n_eff, 0.5 * static_cast<double>(r.n));
  std::printf("[identify] correlations: so-oh %+.3f, so-ha %+.3f, oh-ha %+.3f; collinearity index %.2f (%s); "
              "lag-1 %.3f, n_eff %.0f; %ld simulations (%ld with sensitivities), wall %.1f s\n",
              r.correlation[0][1], r.correlation[0][2], r.correlation[1][2], r.collinearity_index, r.collinearity_verdict.c_str(),
              r.lag1_autocorrelation, r.n_eff, r.simulations, r.sensitivity_simulations, r.wall_s);
}

TEST(ThermalIdentification, SensitivityGradientMatchesFiniteDifference) {
  IdentificationOptions o = fit_options();
  o.bench.solver.rtol = 1e-9;
  o.bench.solver.atol = 1e-11;
  ThermalFitProblem problem(erad2450(), {run_a()}, o);
  const std::vector<double> p{250.0, 200.0, 40.0};
  std::vector<double> g;
  const double F = problem.objective(p, &g);
  ASSERT_EQ(g.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    // Central difference with a 1 % step: its truncation error is ~3e-4 relative here, the integration noise
    // of the objective (rtol 1e-9) ~1e-5; a 0.1 % step has the noise at ~1e-3.
    const double h = 1e-2 * p[j];
    std::vector<double> pp = p, pm = p;
    pp[j] += h;
    pm[j] -= h;
    const double fd = (problem.objective(pp) - problem.objective(pm)) / (2.0 * h);
    std::printf("[identify] dF/d%-28s sensitivity %+.6e  finite difference %+.6e  (rel. %.1e; F = %.4e)\n",
                problem.names()[j].c_str(), g[j], fd, std::abs(g[j] - fd) / std::abs(fd), F);
    EXPECT_NEAR(g[j], fd, 1e-3 * std::abs(fd)) << problem.names()[j];
  }
}

TEST(ThermalIdentification, HeldOutRunIsPredictedAtTheNoiseLevel) {
  const ValidationFold& f = held_out_b().fold;
  std::printf("%s", format_validation({f}, kSigma).c_str());
  EXPECT_EQ(f.held_out, run_b().source);
  EXPECT_LT(f.validation.rms_C, 1.5 * kSigma) << "held out " << f.held_out;
  EXPECT_LT(std::abs(f.validation.mean_C), 0.5 * kSigma) << "held out " << f.held_out;
  EXPECT_EQ(f.validation.samples, run_b().time_s.size() - 1);
  std::printf("[identify] held-out run B: RMS %.3f K (limit %.2f K), mean %+.3f K, std %.3f K, max |dev| %.3f K; fit + validation wall %.1f s\n",
              f.validation.rms_C, 1.5 * kSigma, f.validation.mean_C, f.validation.std_C, f.validation.max_abs_C, held_out_b().wall_s);
}

TEST(ThermalIdentification, ReportsTheCollinearityIndexAndAnIdentifiabilityVerdict) {
  const IdentificationResult& r = fit_a();
  EXPECT_TRUE(std::isfinite(r.collinearity_index));
  EXPECT_GE(r.collinearity_index, 1.0);
  const std::string expected = r.collinearity_index > 20.0 ? "not identifiable" : r.collinearity_index > 10.0 ? "warning" : "ok";
  EXPECT_EQ(r.collinearity_verdict, expected);
  const std::string text = format_identification(r);
  EXPECT_NE(text.find("collinearity index"), std::string::npos) << text;
  EXPECT_NE(text.find("identifiable"), std::string::npos) << text;
  EXPECT_NE(r.identifiability.find("oil temperature alone"), std::string::npos) << r.identifiability;
  if (r.collinearity_index > 10.0) {
    bool warned = false;
    for (const auto& w : r.warnings) warned = warned || w.find("collinearity index") != std::string::npos;
    EXPECT_TRUE(warned);
  }
  ASSERT_EQ(r.correlation.size(), 3u);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(r.correlation[a][a], 1.0, 1e-9);
    for (std::size_t b = 0; b < 3; ++b) EXPECT_NEAR(r.correlation[a][b], r.correlation[b][a], 1e-9);
  }
  std::printf("[identify] %s\n", r.identifiability.c_str());
}

TEST(ThermalIdentification, BadInputIsANamedError) {
  BenchRun no_oil = run_a();
  no_oil.oil_temp_C.clear();
  no_oil.source = "bench_run_without_oil.csv";
  expect_error<InputError>([&] { identify(erad2450(), {no_oil}, fit_options()); },
                           {"bench_run_without_oil.csv", "no measured oil temperature", "oil_temp_C"});
  IdentificationOptions bad = fit_options();
  bad.params.push_back({"gearbox.no_such.alpha", {}, {}, {}});
  expect_error<InputError>([&] { identify(erad2450(), {run_a()}, bad); },
                           {"unknown parameter 'gearbox.no_such.alpha'", "steel_to_oil.alpha0"});
  expect_error<InputError>([] { fit_parameter_set("alpha+oil"); }, {"unknown parameter set 'alpha+oil'"});
  IdentificationOptions out_of_bounds = fit_options();
  out_of_bounds.params[0].start = 5000.0;
  expect_error<InputError>([&] { identify(erad2450(), {run_a()}, out_of_bounds); }, {"steel_to_oil.alpha0", "outside its bounds"});
  expect_error<InputError>([] { identify(erad2450(), {}, fit_options()); }, {"no bench runs"});
  expect_error<InputError>([] { leave_one_run_out(erad2450(), {run_a()}, fit_options()); }, {"at least two runs"});
}


// The command-line tool: two synthetic one-cycle runs, `edrive identify` on both with the leave-one-run-out
// validation and a JSON summary; a run without oil_temp_C is a named error.
using test::CliRun;
using test::run_cli;

TEST(ThermalIdentification, CommandLineSynthesizesIdentifiesAndValidates) {
  const std::string dir = ::testing::TempDir();
  const std::string a = dir + "ident_a.csv", b = dir + "ident_b.csv", js = dir + "ident.json";
  std::filesystem::remove(js);
  const CliRun ra = run_cli("synthesize-run --out " + a + " --cycles 1 --noise-K 0.5 --seed 3 --alpha 320,300,30");
  ASSERT_EQ(ra.code, 0) << ra.output;
  const CliRun rb = run_cli("synthesize-run --out " + b + " --cycles 1 --torque-scale 0.8 --ambient 20 --seed 4");
  ASSERT_EQ(rb.code, 0) << rb.output;
  ASSERT_TRUE(read_bench_run(a).has_measured_oil());
  const CliRun r = run_cli("identify --runs " + a + "," + b + " --starts 2 --seed 5 --json " + js);
  std::printf("%s", r.output.c_str());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("collinearity index"), std::string::npos);
  EXPECT_NE(r.output.find("leave-one-run-out validation (2 folds"), std::string::npos);
  std::ifstream f(js);
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_EQ(j.at("parameters").size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const double v = j["parameters"][k]["value"], se = j["parameters"][k]["se_autocorrelation"];
    EXPECT_LT(std::abs(v - kTrueAlpha[k]), 3.0 * se) << j["parameters"][k]["name"];
  }
  EXPECT_EQ(j.at("starts").size(), 2u);
  ASSERT_EQ(j.at("leave_one_run_out").size(), 2u);
  for (const auto& fold : j["leave_one_run_out"]) EXPECT_LT(fold["validation"]["rms_C"].get<double>(), 1.5 * kSigma);
  EXPECT_TRUE(j.at("collinearity").contains("verdict"));

  // Bad input through the tool: the run without a measured oil temperature, an unknown parameter.
  const std::string no_oil = dir + "ident_no_oil.csv";
  write_bench_run(bench_programme(), no_oil);
  const CliRun e1 = run_cli("identify --runs " + no_oil);
  EXPECT_EQ(e1.code, 1) << e1.output;
  EXPECT_NE(e1.output.find(no_oil + " has no measured oil temperature (column oil_temp_C)"), std::string::npos) << e1.output;
  const CliRun e2 = run_cli("identify --runs " + a + " --params steel_to_oil.alpha0,no_such.alpha");
  EXPECT_EQ(e2.code, 1) << e2.output;
  EXPECT_NE(e2.output.find("unknown parameter 'no_such.alpha'"), std::string::npos) << e2.output;
}

}  // namespace
}  // namespace edrive::thermal

namespace edrive::thermal {
namespace {
TEST(ThermalIdentification, CapacitySensitivityGradientMatchesFiniteDifference) {
  IdentificationOptions o;
  o.params = fit_parameter_set("alpha+mass");
  o.params.erase(o.params.begin(), o.params.begin() + 3);  // the three capacities
  o.bench.solver.rtol = 1e-9;
  o.bench.solver.atol = 1e-11;
  ThermalFitProblem problem(erad2450(), {run_a()}, o);
  std::vector<double> p = problem.start();
  for (double& v : p) v *= 0.8;
  std::vector<double> g;
  problem.objective(p, &g);
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double h = 1e-2 * p[j];
    std::vector<double> pp = p, pm = p;
    pp[j] += h;
    pm[j] -= h;
    const double fd = (problem.objective(pp) - problem.objective(pm)) / (2.0 * h);
    std::printf("[identify] dF/d%-28s sensitivity %+.6e  finite difference %+.6e  (rel. %.1e)\n", problem.names()[j].c_str(), g[j], fd,
                std::abs(g[j] - fd) / std::abs(fd));
    EXPECT_NEAR(g[j], fd, 1e-3 * std::abs(fd)) << problem.names()[j];
  }
}
}  // namespace
}  // namespace edrive::thermal
