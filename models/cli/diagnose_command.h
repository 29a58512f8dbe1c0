// `edrive diagnose --measured FILE` (which physical effect is missing) and `edrive synthesize` (synthetic
// measurements with a hidden effect, for testing the diagnosis and planning experiments).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "models/cli/command_table.h"

namespace edrive::cli {

void add_diagnose_commands(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
