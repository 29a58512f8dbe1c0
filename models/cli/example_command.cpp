#include "models/cli/example_command.h"

#include <chrono>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lib/error.h"
#include "models/examples/example_catalog.h"

namespace edrive::cli {

int run_example_command(const ExampleCommandOptions& o, std::ostream& os) {
  using models::example_catalog;
  if (o.list) {
    os << "Examples (StopTime, Interval of the example's experiment annotation):\n";
    for (const auto& e : example_catalog())
      os << fmt::format("  {:<16} {} (StopTime {} s, Interval {} s): {}\n", e.name, e.modelica_name, e.stop_time_s,
                        e.interval_s, e.description);
    return 0;
  }
  if (o.name.empty()) throw InputError("edrive example: give an example NAME (see `edrive example --list`)");
  if (o.out_csv.empty()) throw InputError(fmt::format("edrive example {}: give --out FILE.csv", o.name));
  const models::ExampleInfo& info = models::find_example(o.name);
  models::ExampleRunOptions run;
  if (o.stop_s > 0.0) run.stop_time_s = o.stop_s;
  if (o.interval_s > 0.0) run.interval_s = o.interval_s;
  const auto t0 = std::chrono::steady_clock::now();
  const models::ExampleTable table = models::run_example_to_csv(info.name, o.out_csv, run);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int mode_changes = 0;
  for (const auto& ev : table.events) mode_changes += ev.components.empty() ? 0 : 1;
  os << fmt::format("{}: {} rows x {} columns to {} ({} steps, {} events with a mode change, {:.3f} s wall)\n",
                    info.modelica_name, table.rows.size(), table.names.size(), o.out_csv, table.stats.steps,
                    mode_changes, wall_s);
  return 0;
}

void add_example_command(CLI::App& app, CommandTable& table) {
  auto options = std::make_shared<ExampleCommandOptions>();
  auto* cmd = app.add_subcommand("example", "run a bundled example model (Modelica Standard Library examples) and write its CSV");
  cmd->add_option("name", options->name, "example name (see --list)");
  cmd->add_option("--out", options->out_csv, "CSV file for the trajectories (header: Modelica variable names)");
  cmd->add_option("--interval", options->interval_s, "output interval [s] (default: the example's Interval)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stop", options->stop_s, "stop time [s] (default: the example's StopTime)")->check(CLI::PositiveNumber);
  cmd->add_flag("--list", options->list, "list the examples with their experiment settings");
  table.add(cmd, [options](std::ostream& os) { return run_example_command(*options, os); });
}

}  // namespace edrive::cli
