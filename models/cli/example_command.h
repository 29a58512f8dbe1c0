// `edrive example NAME --out FILE.csv [--interval S] [--stop S]` and `edrive example --list`: runs one of the
// bundled example models (models/examples/example_catalog.h) at its own experiment settings and writes
// its trajectories with the Modelica variable names as the CSV header.
#pragma once

#include <ostream>
#include <string>

#include "models/cli/command_table.h"

namespace edrive::cli {

struct ExampleCommandOptions {
  std::string name;
  std::string out_csv;
  double interval_s = 0.0;  // 0: the example's Interval
  double stop_s = 0.0;      // 0: the example's StopTime
  bool list = false;
};

// Runs the command; returns the process exit code. Throws edrive::Error on failures (unknown example,
// solver failure, unwritable file).
int run_example_command(const ExampleCommandOptions& options, std::ostream& os);

// Adds the `example` subcommand to the tool and its run to `table`.
void add_example_command(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
