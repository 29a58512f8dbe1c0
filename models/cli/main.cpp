// The `edrive` command-line tool. Every command registers into one CommandTable; main parses and runs the one
// given. Every error ends with a message naming what failed and exit code 1 (2: an internal error).
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "lib/error.h"
#include "models/cli/bench_commands.h"
#include "models/cli/chain_command.h"
#include "models/cli/command_table.h"
#include "models/cli/cycle_command.h"
#include "models/cli/diagnose_command.h"
#include "models/cli/example_command.h"
#include "models/cli/identify_command.h"
#include "models/cli/thermal_command.h"

int main(int argc, char** argv) {
  CLI::App app{"edrive: power losses of electric-vehicle transmissions (acausal DAE models, SUNDIALS IDA + KLU)"};
  app.require_subcommand(1);

  edrive::cli::CommandTable commands;
  edrive::cli::add_chain_command(app, commands);
  edrive::cli::add_bench_commands(app, commands);
  edrive::cli::add_example_command(app, commands);
  edrive::cli::add_diagnose_commands(app, commands);
  edrive::cli::add_thermal_commands(app, commands);
  edrive::cli::add_cycle_command(app, commands);
  edrive::cli::add_identify_commands(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    const int rc = commands.run_parsed(std::cout);
    return rc < 0 ? 0 : rc;
  } catch (const edrive::Error& e) {
    std::cerr << "edrive: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "edrive: internal error: " << e.what() << "\n";
    return 2;
  }
}
