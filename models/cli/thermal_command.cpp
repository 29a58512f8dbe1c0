#include "models/cli/thermal_command.h"
#include "models/cli/warning_report.h"
#include "models/cli/cli_common.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/analysis/map_io.h"
#include "models/analysis/plots.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_programme.h"
#include "models/thermal/gearbox_variant.h"
#include "models/thermal/loss_table.h"
#include "models/thermal/thermal_bench.h"

namespace edrive::cli {

namespace {
void write_traces(const thermal::ThermalRunResult& r, const thermal::BenchRun& run, const std::string& path,
                  bool whitespace) {
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  const char* sep = whitespace ? " " : ",";
  f << (whitespace ? "# " : "") << "time_s";
  for (const auto& [node, trace] : r.temperatures_C) f << sep << "T_" << node << "_C";
  if (run.has_measured_oil()) f << sep << "T_oil_measured_C";
  f << sep << "total_loss_W";
  for (const auto& c : r.loss_columns) f << sep << c;
  f << "\n";
  const thermal::BenchRun* m = run.has_measured_oil() ? &run : nullptr;
  for (std::size_t s = 0; s < r.time_s.size(); ++s) {
    f << fmt::format("{:.6g}", r.time_s[s]);
    for (const auto& [node, trace] : r.temperatures_C) f << sep << fmt::format("{:.4f}", trace[s]);
    if (m) {
      // The measured trace at the same time (the output grid is the run's own unless --interval changes it).
      std::size_t k = 0;
      while (k + 1 < m->time_s.size() && m->time_s[k + 1] <= r.time_s[s]) ++k;
      f << sep << fmt::format("{:.4f}", m->oil_temp_C[k]);
    }
    f << sep << fmt::format("{:.3f}", r.total_loss_W[s]);
    for (const auto& col : r.loss_W) f << sep << fmt::format("{:.3f}", col[s]);
    f << "\n";
  }
  if (!f) throw InputError(fmt::format("{}: write failed", path));
}
}  // namespace

int run_thermal(const ThermalCommandOptions& o, std::ostream& os, WarningLog* outer) {
  WarningLog warnings;  // the loss-table bench's (if any) and the thermal run's
  const std::string model_path = o.model.empty() ? default_model() : o.model;
  const gearbox::GearboxSpec spec = gearbox::read_gearbox_spec(model_path);
  const thermal::BenchRun run = o.run.empty() ? thermal::bench_programme() : thermal::read_bench_run(o.run);
  thermal::ThermalBenchOptions bo;
  bo.input_lag_s = o.lag_s;
  bo.ambient_C = o.ambient_C;
  const thermal::GearboxVariant variant = thermal::parse_gearbox_variant(o.gearbox, "--gearbox");
  std::unique_ptr<thermal::ThermalBench> bench;
  std::string gearbox_text = "physical gearbox (every loss at the temperature of the part it heats)";
  if (variant == thermal::GearboxVariant::Map) {
    Table3D table = [&] {
      if (!o.loss_table.empty()) return thermal::read_loss_table(o.loss_table);
      gearbox::GearboxBench map_bench(spec);
      Table3D generated = thermal::generate_loss_table(map_bench, thermal::default_loss_table_grid());
      warnings.merge(map_bench.warning_log());
      return generated;
    }();
    const double ratio = spec.overall_ratio();
    gearbox_text = fmt::format("map-based gearbox ({})", o.loss_table.empty() ? "loss table generated from the model" : o.loss_table);
    bench = std::make_unique<thermal::ThermalBench>(
        spec, [table, ratio](System& s) { return thermal::build_map_gearbox(s, ratio, table); }, run, bo);
  } else {
    bench = std::make_unique<thermal::ThermalBench>(spec, run, bo);
  }
  const thermal::ThermalRunResult r = bench->simulate();

  os << fmt::format("thermal bench run: {} ({:.0f} s, {} samples) on {}\n", o.run.empty() ? "the bundled programme" : o.run,
                    run.duration_s(), run.time_s.size(), model_path);
  os << fmt::format("  {}; heat path: losses -> {} -> oil -> housing -> ambient\n", gearbox_text,
                    word_for(spec.thermal->losses_into, gearbox::kLossHeatNodeWords));
  os << fmt::format("  IDA + KLU: {} unknowns, {} steps, wall {:.3f} s (real-time factor {:.0f})\n", bench->model().size(),
                    r.stats.steps, r.wall_s, run.duration_s() / std::max(r.wall_s, 1e-9));
  for (const auto& [node, trace] : r.temperatures_C)
    os << fmt::format("  {:<8} {:6.1f} -> {:6.1f} degC (max {:6.1f})\n", node, trace.front(), trace.back(),
                      *std::max_element(trace.begin(), trace.end()));
  double total_Wh = 0.0;
  for (const auto& [cls, Wh] : r.class_energy_Wh) total_Wh += Wh;
  os << fmt::format("  loss energy {:.1f} Wh:", r.loss_energy_J / 3600.0);
  for (const auto& [cls, Wh] : r.class_energy_Wh)
    os << fmt::format(" {} {:.1f} Wh ({:.0f} %)", cls, Wh, 100.0 * Wh / std::max(total_Wh, 1e-12));
  os << "\n";
  os << fmt::format("  energy balance: losses {:.1f} kJ = stored {:.1f} kJ + to ambient {:.1f} kJ (error {:.1e} relative)\n",
                    r.loss_energy_J / 1e3, r.stored_energy_J / 1e3, r.ambient_energy_J / 1e3,
                    std::abs(r.loss_energy_J - r.stored_energy_J - r.ambient_energy_J) / std::max(r.loss_energy_J, 1e-12));
  if (r.compared)
    os << fmt::format("  oil temperature, simulated - measured: mean {:+.2f} degC, std. dev. {:.2f} degC, max |dev| {:.2f} degC\n"
                      "  (reference study: mean -1..0 degC, std. dev. up to 2.5 degC)\n",
                      r.mean_dev_C, r.std_dev_C, r.max_abs_dev_C);
  warnings.merge(bench->warning_log());

  if (!o.out.empty()) {
    write_traces(r, run, o.out, false);
    os << "  traces: " << o.out << "\n";
  }
  if (!o.plots.empty()) {
    std::filesystem::create_directories(o.plots);
    const std::string dat = o.plots + "/thermal_traces.dat";
    write_traces(r, run, dat, true);
    std::vector<std::pair<int, std::string>> temps;
    int col = 2;
    for (const auto& [node, trace] : r.temperatures_C) temps.push_back({col++, node});
    if (run.has_measured_oil()) temps.push_back({col++, "oil measured"});
    const auto p1 = analysis::plot_traces(dat, temps, o.plots, "thermal_temperatures", "Bench run: node temperatures", "temperature [degC]");
    std::vector<std::pair<int, std::string>> losses = {{col, "total"}};
    for (std::size_t k = 0; k < r.loss_columns.size(); ++k) losses.push_back({col + 1 + static_cast<int>(k), r.loss_columns[k]});
    analysis::plot_traces(dat, losses, o.plots, "thermal_losses", "Bench run: losses", "loss [W]");
    os << "  pictures: " << (p1.ok ? o.plots + "/thermal_temperatures.png, thermal_losses.png" : p1.message) << "\n";
  }
  if (!o.json.empty()) {
    nlohmann::json j;
    j["run"] = o.run.empty() ? "bundled programme" : o.run;
    j["gearbox"] = thermal::to_string(variant);
    j["duration_s"] = run.duration_s();
    j["oil_temp_max_C"] = r.oil_temp_max_C;
    j["oil_temp_end_C"] = r.oil_temp_end_C;
    j["loss_energy_Wh"] = r.loss_energy_J / 3600.0;
    j["class_energy_Wh"] = r.class_energy_Wh;
    j["stored_energy_J"] = r.stored_energy_J;
    j["ambient_energy_J"] = r.ambient_energy_J;
    if (r.compared) {
      j["mean_dev_C"] = r.mean_dev_C;
      j["std_dev_C"] = r.std_dev_C;
      j["max_abs_dev_C"] = r.max_abs_dev_C;
    } else {
      j["mean_dev_C"] = nullptr;
      j["std_dev_C"] = nullptr;
      j["max_abs_dev_C"] = nullptr;
    }
    j["wall_s"] = r.wall_s;
    j["steps"] = r.stats.steps;
    j["unknowns"] = bench->model().size();
    j["warnings"] = warnings_json(warnings);
    analysis::write_json(j, o.json);
  }
  finish_warnings(warnings, outer, os);
  return 0;
}

void add_thermal_commands(CLI::App& app, CommandTable& table) {
  auto to = std::make_shared<ThermalCommandOptions>();
  to->model = default_model();
  auto* th = app.add_subcommand("thermal", "bench temperature run of the gearbox with its thermal network");
  th->add_option("--model", to->model, "gearbox data file with a \"thermal\" section")->capture_default_str();
  th->add_option("--run", to->run, "bench run CSV: time_s, input_torque_Nm, output_speed_rpm [, ambient_C, oil_temp_C] "
                                   "(default: the bundled synthetic programme)");
  th->add_option("--gearbox", to->gearbox, "physical | map (the 3-D loss table)")->capture_default_str();
  th->add_option("--loss-table", to->loss_table, "loss table CSV for --gearbox map (default: generated from the model)");
  th->add_option("--lag", to->lag_s, "first-order lag [s] on the measured inputs (0: none)")->check(CLI::NonNegativeNumber);
  th->add_option("--ambient", to->ambient_C, "ambient temperature [degC] when the run has no ambient_C column")->capture_default_str();
  th->add_option("--out", to->out, "write the temperature and loss traces (CSV)");
  th->add_option("--json", to->json, "write a JSON summary");
  th->add_option("--plots", to->plots, "write pictures into this directory");

  auto prog = std::make_shared<thermal::ProgrammeOptions>();
  auto prog_out = std::make_shared<std::string>("bench_programme.csv");
  auto* pr = app.add_subcommand("bench-programme", "write the bundled synthetic bench temperature programme (two 1700 s cycles)");
  pr->add_option("--out", *prog_out, "CSV file")->capture_default_str();
  pr->add_option("--cycles", prog->cycles, "number of cycles")->capture_default_str()->check(CLI::PositiveNumber);
  pr->add_option("--ambient", prog->ambient_C, "ambient temperature [degC]")->capture_default_str();
  pr->add_option("--torque-scale", prog->torque_scale, "scale on every input torque")->capture_default_str();
  pr->add_option("--speed-scale", prog->speed_scale, "scale on every speed")->capture_default_str();

  auto lt_model = std::make_shared<std::string>(default_model());
  auto lt_out = std::make_shared<std::string>("loss_table.csv");
  auto* lt = app.add_subcommand("loss-table", "the 3-D loss table (oil temperature x output speed x output torque, motor and "
                                              "generator) of the map-based gearbox");
  lt->add_option("--model", *lt_model, "gearbox data file")->capture_default_str();
  lt->add_option("--out", *lt_out, "CSV file")->capture_default_str();

  table.add(th, [to](std::ostream& os) { return run_thermal(*to, os); });
  table.add(pr, [prog, prog_out](std::ostream& os) {
    thermal::write_bench_run(thermal::bench_programme(*prog), *prog_out);
    os << "bench programme written to " << *prog_out << "\n";
    return 0;
  });
  table.add(lt, [lt_model, lt_out](std::ostream& os) {
    gearbox::GearboxBench bench(gearbox::read_gearbox_spec(*lt_model));
    const auto grid = thermal::default_loss_table_grid();
    const Table3D table3d = thermal::generate_loss_table(bench, grid);
    thermal::write_loss_table(table3d, *lt_out);
    os << fmt::format("loss table ({} x {} x {} points, motor and generator) written to {}\n", grid.oil_temp_C.size(),
                      grid.output_speed_rpm.size(), grid.output_torque_Nm.size(), *lt_out);
    return 0;
  });
}

}  // namespace edrive::cli
