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

// Times bench.simulate(); counters: unknowns, IDAS steps of the last run, simulated seconds per wall second.
// (The oil temperature the runs reach is checked by tests/models/test_thermal_bench.cpp, not here.)
void time_runs(benchmark::State& state, edrive::thermal::ThermalBench& bench) {
  long steps = 0;
  for (auto _ : state) {
    const auto r = bench.simulate();
    steps = r.stats.steps;
    benchmark::DoNotOptimize(steps);
  }
  state.counters["unknowns"] = bench.model().size();
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["real_time_factor"] = benchmark::Counter(bench.run().duration_s(), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ThermalRunPhysical(benchmark::State& state) {
  edrive::thermal::ThermalBench bench(edrive::gearbox::read_gearbox_spec(kModel), edrive::thermal::bench_programme());
  time_runs(state, bench);
}

void BM_ThermalRunMapBased(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  edrive::gearbox::GearboxBench map_bench(spec);
  const auto table = edrive::thermal::generate_loss_table(map_bench, edrive::thermal::default_loss_table_grid());
  const double ratio = spec.overall_ratio();
  edrive::thermal::ThermalBench bench(spec, [&](edrive::System& s) { return edrive::thermal::build_map_gearbox(s, ratio, table); },
                                      edrive::thermal::bench_programme());
  time_runs(state, bench);
}

void BM_ThermalRunPhysicalWithSensitivities(benchmark::State& state) {
  edrive::thermal::ThermalBenchOptions o;
  o.sensitivity_params = {"thermal_bench.thermal.steel_to_oil.alpha0", "thermal_bench.thermal.oil_to_housing.alpha",
                          "thermal_bench.thermal.housing_to_ambient.alpha"};
  edrive::thermal::ThermalBench bench(edrive::gearbox::read_gearbox_spec(kModel), edrive::thermal::bench_programme(), o);
  time_runs(state, bench);
}

}  // namespace

BENCHMARK(BM_ThermalRunPhysical)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_ThermalRunMapBased)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_ThermalRunPhysicalWithSensitivities)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_MAIN();
