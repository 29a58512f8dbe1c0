// Benchmark of the cycle run (issue 7): the eRAD2450 SUV on the WLTC class 3b (1800 s) with the thermal network,
// physical gearbox (target < 1 s) and map-based gearbox (target < 0.2 s; the loss table is generated once
// outside the timed loop). Each iteration builds the model and simulates the whole cycle with the default output
// grid (0.5 s) and post-processing, i.e. what `edrive cycle` does after reading its inputs. Baseline: the same
// runs at rtol 1e-6 (the reference accuracy; the default is 1e-4, docs/vehicle.md "Solver settings").
#include <benchmark/benchmark.h>

#include "models/erad2450/erad2450_vehicle.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/vehicle/drive_cycle.h"

namespace {

const std::string kModels = std::string(EDRIVE_SOURCE_DIR) + "/models";

void run(benchmark::State& state, const std::string& gearbox, double rtol = 0.0) {
  const auto spec = edrive::gearbox::read_gearbox_spec(kModels + "/erad2450/erad2450.json");
  const auto cycle = edrive::vehicle::load_drive_cycle("wltc", kModels);
  edrive::erad2450::VehicleOptions o;
  o.gearbox = edrive::thermal::parse_gearbox_variant(gearbox, "gearbox");
  if (o.gearbox == edrive::thermal::GearboxVariant::Map) o.loss_table = edrive::erad2450::generate_vehicle_loss_table(spec);
  if (rtol > 0.0) o.solver.rtol = rtol;
  double kinetic_error = 0;
  double steps = 0, unknowns = 0, loss_Wh = 0;
  for (auto _ : state) {
    edrive::erad2450::Erad2450Vehicle car(spec, cycle, o);
    const auto r = car.simulate();
    steps = static_cast<double>(r.stats.steps);
    unknowns = r.unknowns;
    loss_Wh = r.loss_energy_Wh;
    kinetic_error = r.energy.kinetic_integration_error;
    benchmark::DoNotOptimize(r.loss_energy_Wh);
  }
  state.counters["steps"] = steps;
  state.counters["unknowns"] = unknowns;
  state.counters["loss_Wh"] = loss_Wh;
  state.counters["kinetic_err"] = kinetic_error;
  // Real-time factor: simulated seconds per wall second.
  state.counters["real_time_factor"] =
      benchmark::Counter(cycle.duration_s(), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WltcPhysicalGearbox(benchmark::State& state) { run(state, "physical"); }
void BM_WltcMapGearbox(benchmark::State& state) { run(state, "map"); }
// Baseline in the same run: the reference-accuracy setting rtol 1e-6 (docs/performance.md gives the ratios).
void BM_WltcPhysicalGearboxRtol1e6(benchmark::State& state) { run(state, "physical", 1e-6); }
void BM_WltcMapGearboxRtol1e6(benchmark::State& state) { run(state, "map", 1e-6); }

}  // namespace

BENCHMARK(BM_WltcPhysicalGearbox)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_WltcMapGearbox)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_WltcPhysicalGearboxRtol1e6)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_WltcMapGearboxRtol1e6)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
