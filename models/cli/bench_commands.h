// The bench commands of the `edrive` tool: map, compare, calibrate, and the demo (the eRAD2450 case study).
#pragma once

#include <CLI/CLI.hpp>

#include "models/cli/command_table.h"

namespace edrive::cli {

// Adds the subcommands to the tool and their runs to `table`.
void add_bench_commands(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
