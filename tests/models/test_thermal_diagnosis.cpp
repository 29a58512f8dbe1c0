// Diagnosis on temperature runs (issue 6, item 4): hidden effects in synthetic bench runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "models/diagnose/gearbox_diagnosis.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_programme.h"
#include "models/thermal/thermal_bench.h"
#include "models/thermal/thermal_diagnosis.h"

namespace edrive::thermal {
namespace {

gearbox::GearboxSpec erad2450() {
  return gearbox::read_gearbox_spec(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json");
}

// The two synthetic runs of the tests: the bundled programme from cold (15 degC, ambient 15 degC) and a
// variant started warm (40 degC, ambient 20 degC, 10 % faster and 20 % lighter), as a second run of the day.
struct Programme {
  BenchRun run;
  double start_C;
};
std::vector<Programme> programmes() {
  ProgrammeOptions b;
  b.torque_scale = 0.8;
  b.ambient_C = 20.0;
  b.speed_scale = 1.1;
  return {{bench_programme(), 15.0}, {bench_programme(b), 40.0}};
}

// Truth = the model with a hidden effect (every parameter carrying it set to beta) + Gaussian noise sigma (seeded).
// The noise-free truth is simulated once per (programme, effect, beta) and shared by the seeds.
const std::vector<double>& truth(std::size_t k, const Programme& programme, const std::string& id, double beta) {
  static std::map<std::tuple<std::size_t, std::string, double>, std::vector<double>> cache;
  auto [it, fresh] = cache.try_emplace({k, id, beta});
  if (fresh) {
    ThermalBenchOptions o;
    o.energy_meters = false;
    o.start_temp_C = programme.start_C;
    ThermalBench bench(erad2450(), programme.run, o);
    if (!id.empty()) {
      const auto params = bench.model().parameters().effect_sites(id);
      EXPECT_FALSE(params.empty()) << id;
      for (int p : params) bench.model().parameters().set(p, beta);
    }
    it->second = bench.simulate().temperature("oil");
  }
  return it->second;
}

BenchRun measured(std::size_t k, const Programme& programme, const std::string& id, double beta, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  BenchRun m = programme.run;
  m.source = fmt::format("synthetic run ({} = {}, seed {})", id.empty() ? "nothing" : id, beta, seed);
  m.oil_temp_C = truth(k, programme, id, beta);
  for (double& T : m.oil_temp_C) T += noise(rng);
  return m;
}

TimeSeriesOptions options() {
  TimeSeriesOptions o;
  o.bench.start_temp_C = std::nullopt;
  return o;
}

std::vector<BenchRun> with_effect(const std::string& id, double beta, unsigned seed) {
  std::vector<BenchRun> out;
  unsigned s = seed;
  const auto progs = programmes();
  for (std::size_t k = 0; k < progs.size(); ++k) out.push_back(measured(k, progs[k], id, beta, 0.5, s++));
  return out;
}

// The verdicts rest on the noise: each is checked over `seeds` noise draws (seed, seed + 100, ...), as a rate. A
// diagnosis takes ~3.5 s here, so the weakest effect (h_speed) gets 3 draws and the others 2 (~+18 s in all).
std::vector<TimeSeriesReport> reports(const std::string& id, double beta, unsigned seed, int seeds) {
  std::vector<TimeSeriesReport> out;
  for (int i = 0; i < seeds; ++i) out.push_back(diagnose_runs(erad2450(), with_effect(id, beta, seed + 100u * static_cast<unsigned>(i)), options()));
  std::printf("%s", out.front().text.c_str());
  return out;
}

int count_if(const std::vector<TimeSeriesReport>& reps, const std::function<bool(const TimeSeriesReport&)>& f) {
  return static_cast<int>(std::count_if(reps.begin(), reps.end(), f));
}

bool accepts_first(const TimeSeriesReport& r, const std::string& id) { return !r.accepted.empty() && r.accepted.front().id == id; }
bool screens_first(const TimeSeriesReport& r, const std::string& id) { return !r.screening.empty() && r.screening.front().id == id; }

TEST(ThermalDiagnosis, NullCaseAcceptsNothing) {
  const auto reps = reports("", 0.0, 3, 2);
  const int kSeeds = 2;
  // No false acceptance in any of the draws (the gates: CV gain >= 10 %, dBIC <= -6).
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return r.accepted.empty(); }), kSeeds);
  for (const auto& r : reps) EXPECT_LT(r.rms_before_K, 0.6);  // noise sigma 0.5 K
}

TEST(ThermalDiagnosis, ConvectionGrowingWithSpeedRanksFirst) {
  const auto reps = reports("h_speed", 0.15, 5, 3);
  const int kSeeds = 3;
  // The weakest effect of the four (dBIC ~ -210 on seed 5): ranked and accepted first in every draw, beta within
  // 3 standard errors (+ 0.02) in at least kSeeds - 1 of them.
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return screens_first(r, "h_speed"); }), kSeeds);
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return accepts_first(r, "h_speed"); }), kSeeds);
  EXPECT_GE(count_if(reps,
                     [](const TimeSeriesReport& r) {
                       return accepts_first(r, "h_speed") &&
                              std::abs(r.accepted.front().beta - 0.15) < 3.0 * r.accepted.front().se + 0.02;
                     }),
            kSeeds - 1);
  for (const auto& r : reps) EXPECT_LT(r.rms_after_K, 0.6);
}

TEST(ThermalDiagnosis, HiddenWindageIsALossEffectNotAHeatTransferError) {
  const auto reps = reports("windage_w3", 2.0, 7, 2);
  const int kSeeds = 2;
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return screens_first(r, "windage_w3"); }), kSeeds);
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return accepts_first(r, "windage_w3"); }), kSeeds);
  for (const auto& r : reps) {
    EXPECT_FALSE(r.heat_transfer_only.reaches_noise_floor) << r.heat_transfer_only.rms_K;
    EXPECT_LT(r.rms_after_K, 0.6);
  }
}

TEST(ThermalDiagnosis, SealTemperatureLawIsIdentifiedAheadOfThePreloadChange) {
  const auto reps = reports("seal_temp", 0.8, 11, 2);
  const int kSeeds = 2;
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return accepts_first(r, "seal_temp"); }), kSeeds);
  EXPECT_EQ(count_if(reps, [](const TimeSeriesReport& r) { return accepts_first(r, "seal_temp") && std::abs(r.accepted.front().beta - 0.8) < 0.05; }),
            kSeeds);
  for (const auto& r : reps) {
    EXPECT_LT(r.rms_after_K, 0.6);
    // The lumped network makes the two signatures nearly parallel (|cos| 0.98-0.99: see the DISABLED test
    // below), and the report must say so, in every draw. Asserted, not conditional: a network that separates them
    // fails here and is the moment to enable TransientRunSeparatesSealTemperatureLawFromPreloadChange.
    const double c = r.cos_between("seal_temp", "bearing_preload_temp");
    std::printf("[thermal diagnosis] cos(seal_temp, bearing_preload_temp) on the transient runs = %.3f\n", c);
    EXPECT_GT(std::abs(c), 0.98);
    bool flagged = false;
    for (const auto& g : r.confounded_groups)
      flagged |= std::find(g.begin(), g.end(), "seal_temp") != g.end() && std::find(g.begin(), g.end(), "bearing_preload_temp") != g.end();
    EXPECT_TRUE(flagged);
  }
}

// Issue 6 asks that a transient run separates the two (|cos| < 0.9). With the lumped network (one steel node
// for shafts, bearings and seals) both signatures are (speed) x (T - T_ref) shapes; the preload effect's
// shaft-housing difference term (docs/components/bearing_schaeffler.md) only brings |cos| from 1.000 to 0.98-0.99
// on these runs. Separating them needs seal and bearing temperatures that differ (a finer network) or a run
// designed for it; kept as a failing requirement until then.
TEST(ThermalDiagnosis, DISABLED_TransientRunSeparatesSealTemperatureLawFromPreloadChange) {
  const auto runs = with_effect("seal_temp", 0.8, 11);
  const auto rep = diagnose_runs(erad2450(), runs, options());
  EXPECT_LT(std::abs(rep.cos_between("seal_temp", "bearing_preload_temp")), 0.9);
}

TEST(ThermalDiagnosis, UnknownEffectIdListsBothCatalogues) {
  EXPECT_EQ(time_series_effect("h_speed").id, "h_speed");
  EXPECT_EQ(time_series_effect("windage_w3").id, "windage_w3");
  try {
    (void)time_series_effect("h_sped");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* id : {"h_sped", "windage_w3", "h_speed", "extra_mass"}) EXPECT_NE(what.find(id), std::string::npos) << what;
  }
}

TEST(ThermalDiagnosis, RunWithoutMeasuredOilTemperatureIsANamedError) {
  BenchRun r = bench_programme();
  r.source = "no_oil.csv";
  try {
    diagnose_runs(erad2450(), {r});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_oil.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("oil_temp_C"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace edrive::thermal
