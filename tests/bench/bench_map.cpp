// Benchmark of the main job: the whole default eRAD2450 map (34 points x 2 temperatures x 2 modes = 136 operating
// points) by direct steady-state solves warm-started along the grid. Baseline measured in the same run: the same
// Newton solves, each from the model's start values (no warm start).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "lib/units.h"
#include "models/analysis/map_grid.h"
#include "models/analysis/operating_point.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/diagnose/gearbox_diagnosis.h"
#include "models/diagnose/synthetic_measurement.h"
#include "models/gearbox/gearbox_spec.h"

namespace {

const std::string kModel = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json";

void BM_Erad2450MapSteadyState(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  edrive::gearbox::GearboxBench bench(spec);
  const auto ops = edrive::analysis::MapGrid{}.points();
  for (auto _ : state) {
    const auto points = bench.solve_all(ops);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(ops.size());
  state.counters["per_point_us"] = benchmark::Counter(static_cast<double>(ops.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                                        benchmark::Counter::kInvert);
  state.counters["unknowns"] = bench.model().size();
}

void BM_Erad2450MapColdStart(benchmark::State& state) {
  // Baseline: every point solved from the model's start values (no warm start along the grid).
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  edrive::gearbox::GearboxBench bench(spec);
  const auto ops = edrive::analysis::MapGrid{}.points();
  int fallbacks = 0;
  for (auto _ : state) {
    for (const auto& op : ops) {
      bench.reset_state();
      fallbacks += bench.solve(op).used_transient_fallback ? 1 : 0;
    }
  }
  state.counters["points"] = static_cast<double>(ops.size());
  state.counters["fallbacks"] = fallbacks;
}

// The full diagnosis of a 68-point two-temperature map (issue target: under 10 s): the whole catalogue, 5-fold
// cross-validation, 200 bootstrap resamples, the nonlinear refit and profile intervals through the model (the
// command line's defaults). state.range(0) = 1 uses the model, 0 the linear path only.
void BM_DiagnoseMap(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  edrive::gearbox::GearboxBench bench(spec);
  edrive::diagnose::SyntheticOptions so;
  so.grid.temperatures_C = {40, 80};
  so.drop_fraction = 0.0;
  so.hidden = {{"windage_w3", 1.5}};
  so.seed = 11;
  const auto measured = edrive::diagnose::synthetic_measurement(bench, so);
  edrive::diagnose::Options opt;
  opt.folds = 5;
  opt.bootstrap = 200;
  opt.nonlinear_trials = 0;
  std::size_t selected = 0;
  for (auto _ : state) {
    const auto in = edrive::diagnose::map_diagnosis_input(bench, spec.lubricants.at(spec.oil), measured, opt, state.range(0) == 1);
    const auto report = edrive::diagnose::diagnose(in.input);
    selected = report.selected.size();
  }
  state.counters["points"] = static_cast<double>(measured.points.size());
  state.counters["selected"] = static_cast<double>(selected);
}

// The real 40 degC measurement shipped under models/ with `edrive diagnose`'s defaults (the noise model for sigma,
// the model in the refit, 200 bootstrap resamples, profile intervals); state.range(0) = 0 is `--no-profile`.
void BM_DiagnoseMeasured40C(benchmark::State& state) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModel);
  edrive::gearbox::GearboxBench bench(spec);
  auto measured = edrive::analysis::read_measured_map(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/measured_loss_40C.csv");
  const edrive::diagnose::NoiseModel noise;
  for (auto& p : measured.points) {
    const double w_out = edrive::units::rpm_to_rad_s(p.op.output_speed_rpm);
    p.sigma_W = noise.sigma_W(p.loss_W, w_out * bench.ratio(), w_out);
  }
  edrive::diagnose::Options opt;
  opt.nonlinear_trials = 0;  // the command line's default
  opt.profile = state.range(0) == 1;
  std::size_t selected = 0;
  for (auto _ : state) {
    const auto in = edrive::diagnose::map_diagnosis_input(bench, spec.lubricants.at(spec.oil), measured, opt, true);
    const auto report = edrive::diagnose::diagnose(in.input);
    selected = report.selected.size();
  }
  state.counters["points"] = static_cast<double>(measured.points.size());
  state.counters["selected"] = static_cast<double>(selected);
}

}  // namespace

BENCHMARK(BM_Erad2450MapSteadyState)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_Erad2450MapColdStart)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_DiagnoseMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_DiagnoseMeasured40C)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
