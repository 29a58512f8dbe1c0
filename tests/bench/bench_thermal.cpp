// Benchmark of the thermal bench run (issue 6 target: a 3400 s run of the physical gearbox with the thermal
// network under 0.5 s): the bundled programme with the physical gearbox, the same run with the map-based gearbox
// (the baseline it is compared against, measured in the same run), and the physical run with the forward
// sensitivities of the three heat-transfer coefficients (the cost of one identification iteration).
#include <benchmark/benchmark.h>

#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_programme.h"
#include "models/thermal/loss_table.h"
#include "models/thermal/thermal_bench.h"

namespace {

const std::string kModel = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json";

void report(benchmark::State& state, double oil_end_C, long steps, double duration_s, int unknowns) {
  state.counters["unknowns"] = unknowns;
  state.counters["steps"] = static_cast<double>(steps);
  (void)oil_end_C;  // checked by the tests (test_thermal_bench.cpp), not reported here
  // Simulated seconds per wall second.
  state.counters["real_time_factor"] = benchmark::Counter(duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ThermalRunPhysical(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  const auto run = edrive::thermal::bench_programme();
  edrive::thermal::ThermalBench bench(spec, run);
  double oil_end_C = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = bench.simulate();
    oil_end_C = r.oil_temp_end_C;
    steps = r.stats.steps;
    benchmark::DoNotOptimize(oil_end_C);
  }
  report(state, oil_end_C, steps, run.duration_s(), bench.model().size());
}

void BM_ThermalRunMapBased(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  const auto run = edrive::thermal::bench_programme();
  edrive::gearbox::GearboxBench map_bench(spec);
  const auto table = edrive::thermal::generate_loss_table(map_bench, edrive::thermal::default_loss_table_grid());
  const double ratio = spec.overall_ratio();
  edrive::thermal::ThermalBench bench(spec, [&](edrive::System& s) { return edrive::thermal::build_map_gearbox(s, ratio, table); },
                                      run);
  double oil_end_C = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = bench.simulate();
    oil_end_C = r.oil_temp_end_C;
    steps = r.stats.steps;
    benchmark::DoNotOptimize(oil_end_C);
  }
  report(state, oil_end_C, steps, run.duration_s(), bench.model().size());
}

void BM_ThermalRunPhysicalWithSensitivities(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  const auto run = edrive::thermal::bench_programme();
  edrive::thermal::ThermalBenchOptions o;
  o.sensitivity_params = {"thermal_bench.thermal.steel_to_oil.alpha0", "thermal_bench.thermal.oil_to_housing.alpha",
                          "thermal_bench.thermal.housing_to_ambient.alpha"};
  edrive::thermal::ThermalBench bench(spec, run, o);
  double oil_end_C = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = bench.simulate();
    oil_end_C = r.oil_temp_end_C;
    steps = r.stats.steps;
    benchmark::DoNotOptimize(oil_end_C);
  }
  report(state, oil_end_C, steps, run.duration_s(), bench.model().size());
}

}  // namespace

BENCHMARK(BM_ThermalRunPhysical)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_ThermalRunMapBased)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_ThermalRunPhysicalWithSensitivities)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_MAIN();
