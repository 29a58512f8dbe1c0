// The eRAD2450 gearbox with its thermal network on a bench temperature run (issue 6).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "lib/error.h"
#include "lib/units.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/thermal/bench_programme.h"
#include "models/thermal/loss_table.h"
#include "models/thermal/thermal_bench.h"
#include "solver/steady_state_solver.h"
#include "tests/test_support.h"

namespace edrive::thermal {
namespace {

using test::expect_error;

gearbox::GearboxSpec erad2450() {
  return gearbox::read_gearbox_spec(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json");
}

TEST(ThermalBenchProgramme, TwoIdenticalCyclesOf1700Seconds) {
  const BenchRun run = bench_programme();
  EXPECT_DOUBLE_EQ(run.duration_s(), 3400.0);  // 2 x 1700 s (the reference run's length)
  ASSERT_EQ(run.time_s.size(), 3401u);         // 1 s samples
  // Identical but for the first ramp: the run starts at the first point, the second cycle ramps into it from
  // the end of the first.
  for (std::size_t i = 5; i < 1700; ++i) {
    EXPECT_DOUBLE_EQ(run.input_torque_Nm[i], run.input_torque_Nm[i + 1700]) << i;
    EXPECT_DOUBLE_EQ(run.output_speed_rpm[i], run.output_speed_rpm[i + 1700]) << i;
  }
  EXPECT_DOUBLE_EQ(run.ambient_C.front(), 15.0);
}

TEST(ThermalBench, ProgrammeWarmsTheBoxAndTheEnergyBalanceCloses) {
  ThermalBench bench(erad2450(), bench_programme());
  const ThermalRunResult r = bench.simulate();
  // Integral of the losses = change of the stored heat + heat to the ambient (issue 6), to 1e-6 relative.
  const double rhs = r.stored_energy_J + r.ambient_energy_J;
  EXPECT_NEAR(r.loss_energy_J, rhs, 1e-6 * r.loss_energy_J)
      << "losses " << r.loss_energy_J << " J, stored " << r.stored_energy_J << " J, to ambient " << r.ambient_energy_J << " J";
  // The loss traces integrate to the same energy (trapezoid on the 1 s output grid, 1e-3).
  double E_classes = 0.0;
  for (const auto& [cls, Wh] : r.class_energy_Wh) E_classes += Wh * 3600.0;
  EXPECT_NEAR(E_classes, r.loss_energy_J, 1e-3 * r.loss_energy_J);
  // The programme is modelled on the reference run (15 degC to about 76 degC over 3400 s): the nominal model
  // must warm the oil by the same order (loose band: the programme is synthetic).
  EXPECT_NEAR(r.temperature("oil").front(), 15.0, 1e-6);
  EXPECT_GT(r.oil_temp_max_C, 55.0);
  EXPECT_LT(r.oil_temp_max_C, 100.0);
  // Heat path steel -> oil -> housing -> ambient: under load the steel is warmest.
  const std::size_t mid = r.time_s.size() / 2;
  EXPECT_GT(r.temperature("steel")[mid], r.temperature("oil")[mid]);
  EXPECT_GT(r.temperature("oil")[mid], r.temperature("housing")[mid]);
  EXPECT_GT(r.temperature("housing")[mid], r.temperature("ambient")[mid]);
  std::printf("[thermal] programme run: oil %.1f -> %.1f degC (max %.1f), loss %.1f Wh, wall %.3f s, %ld steps\n",
              r.temperature("oil").front(), r.oil_temp_end_C, r.oil_temp_max_C, r.loss_energy_J / 3600.0, r.wall_s,
              r.stats.steps);
}

TEST(ThermalBench, LongConstantLoadReachesTheCoupledSteadyState) {
  // A constant point (532 rpm output, 150 N m input) for 30 000 s: the slowest time constant of the network
  // is about C_total / (alpha A)_ambient = ~21 kJ/K / 18 W/K = ~1200 s, so after 25 of them the transient
  // is at its steady state to far below 1 mK.
  BenchRun run;
  run.source = "constant load point";
  run.time_s = {0.0, 30000.0};
  run.input_torque_Nm = {150.0, 150.0};
  run.output_speed_rpm = {532.0, 532.0};
  ThermalBenchOptions o;
  o.ambient_C = 25.0;
  o.output_interval_s = 500.0;
  ThermalBench transient(erad2450(), run, o);
  const ThermalRunResult tr = transient.simulate();

  o.energy_meters = false;  // integrators have no steady state
  ThermalBench steady(erad2450(), run, o);
  SteadyStateSolver solver(steady.model());
  const std::vector<double> guess = steady.initial_state();
  const auto ss = solver.solve(30000.0, guess);
  for (const auto& [node, unknown] : steady.nodes().temperature_unknowns) {
    const auto [col, f] = steady.model().across(unknown);
    const double T_ss = units::kelvin_to_celsius(f * ss.y[static_cast<std::size_t>(col)]);
    EXPECT_NEAR(tr.temperature(node).back(), T_ss, 1e-3) << node;
  }
  // At steady state all the loss leaves to the ambient: P_loss = (alpha A)_housing (T_housing - T_amb).
  const double P = tr.total_loss_W.back();
  const double Q_amb = 30.0 * 0.6 * (tr.temperature("housing").back() - 25.0);
  EXPECT_NEAR(Q_amb, P, 1e-3 * P);
}

TEST(ThermalBench, MapBasedGearboxAgreesWithThePhysicalOneWithinTheTableInterpolationError) {
  const auto spec = erad2450();
  gearbox::GearboxBench bench(spec);
  const LossTableGrid grid = default_loss_table_grid();
  const Table3D table = generate_loss_table(bench, grid);
  // Round trip through the CSV format the CLI writes.
  const std::string path = (std::filesystem::temp_directory_path() / "edrive_loss_table.csv").string();
  write_loss_table(table, path);
  const Table3D read_back = read_loss_table(path);
  ASSERT_EQ(read_back.values().size(), table.values().size());
  for (std::size_t k = 0; k < table.values().size(); ++k) EXPECT_NEAR(read_back.values()[k], table.values()[k], 1e-8 * (1.0 + std::abs(table.values()[k])));
  // At a grid node the table reproduces the bench exactly: 40 degC, 532 rpm, 1100 N m motor.
  {
    analysis::OperatingPoint op{1100.0, 532.0, 40.0, analysis::PowerFlow::Motor};
    const double P = bench.solve(op).loss_W;
    const double w = units::rpm_to_rad_s(532.0);
    EXPECT_NEAR(table(units::celsius_to_kelvin(40.0), w, 1100.0) * w, P, 1e-9 * P);
  }
  // The table's interpolation error at the programme's operating points, half-way between temperature nodes
  // (50 and 70 degC: the run spends most of its time there): the largest relative error is the tolerance.
  const BenchRun run = bench_programme();
  double e_int = 0.0;
  for (const auto& step : reference_programme_cycle())
    for (double T_C : {30.0, 50.0, 70.0}) {
      const double T_out = step.input_torque_Nm * spec.overall_ratio();  // approximately: the table is evaluated at the
      analysis::OperatingPoint op{T_out, step.output_speed_rpm, T_C, analysis::PowerFlow::Motor};  // bench's own torque
      const auto mp = bench.solve(op);
      const double w = units::rpm_to_rad_s(step.output_speed_rpm);
      const double P_tab = table(units::celsius_to_kelvin(T_C), w, T_out) * w;
      e_int = std::max(e_int, std::abs(P_tab - mp.loss_W) / mp.loss_W);
    }
  ThermalBench physical(spec, run);
  const double ratio = spec.overall_ratio();
  ThermalBench mapped(spec, [&](System& s) { return build_map_gearbox(s, ratio, table); }, run);
  const ThermalRunResult a = physical.simulate(), b = mapped.simulate();
  const double dE = std::abs(a.loss_energy_J - b.loss_energy_J) / a.loss_energy_J;
  // The oil temperature rise differs by at most the same relative error.
  double dT = 0.0;
  for (std::size_t s = 0; s < a.time_s.size(); ++s)
    dT = std::max(dT, std::abs(a.temperature("oil")[s] - b.temperature("oil")[s]) / (a.temperature("oil")[s] - 15.0 + 1.0));
  std::printf("[thermal] map vs physical: loss energy %.1f vs %.1f Wh (%.2f %%), table interpolation error %.2f %%, "
              "max oil-rise difference %.2f %%; wall %.3f s vs %.3f s\n",
              a.loss_energy_J / 3600.0, b.loss_energy_J / 3600.0, 100.0 * dE, 100.0 * e_int, 100.0 * dT, a.wall_s, b.wall_s);
  EXPECT_GT(e_int, 0.0);
  EXPECT_LE(dE, e_int);
  EXPECT_LE(dT, e_int);
  // Energy balance of the map-based variant too.
  EXPECT_NEAR(b.loss_energy_J, b.stored_energy_J + b.ambient_energy_J, 1e-6 * b.loss_energy_J);
}

TEST(ThermalBench, BadRunsAreNamedErrors) {
  const std::string dir = (std::filesystem::temp_directory_path() / "edrive_thermal_bad_runs").string();
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  expect_error<InputError>([&] { read_bench_run(write("missing.csv", "time_s,input_torque_Nm\n0,1\n1,2\n")); },
                                         {"missing.csv", "output_speed_rpm"});
  expect_error<InputError>(
      [&] { read_bench_run(write("unsorted.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,1,100\n2,1,100\n1,1,100\n")); },
      {"unsorted.csv:4", "time_s", "increase"});
  expect_error<InputError>(
      [&] { read_bench_run(write("nan.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,1,100\n1,nan,100\n")); },
      {"nan.csv:3", "input_torque_Nm"});
  expect_error<InputError>(
      [&] { read_bench_run(write("neg.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,1,100\n1,1,-5\n")); },
      {"neg.csv:3", "output_speed_rpm", ">= 0"});
  gearbox::GearboxSpec no_thermal = erad2450();
  no_thermal.thermal.reset();
  expect_error<InputError>([&] { ThermalBench b(no_thermal, bench_programme()); }, {"thermal"});
}

}  // namespace
}  // namespace edrive::thermal
