// The thermal commands of the `edrive` tool: `thermal` (a bench temperature run of the gearbox with its thermal
// network), `bench-programme` (writes the bundled synthetic programme) and `loss-table` (the map-based
// gearbox's 3-D loss table).
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "models/cli/command_table.h"

namespace edrive {
class WarningLog;
}

namespace edrive::cli {

struct ThermalCommandOptions {
  std::string model;          // gearbox data file
  std::string run;            // bench run CSV (empty: the bundled programme)
  std::string gearbox = "physical";  // physical | map
  std::string loss_table;     // map-based: table CSV (empty: generated from the model)
  double lag_s = 0.0;
  double ambient_C = 15.0;
  std::string out;            // traces CSV
  std::string json;
  std::string plots;
};

// Runs one thermal bench simulation and reports it (used by the CLI and the demo).
int run_thermal(const ThermalCommandOptions& o, std::ostream& os, WarningLog* outer = nullptr);

void add_thermal_commands(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
