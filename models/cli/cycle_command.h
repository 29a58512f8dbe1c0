// `edrive cycle`: the eRAD2450 SUV on a driving cycle (WLTC class 3b, NEDC or a user trace), with the physical or
// the map-based gearbox and the thermal network (issue 7 item 3). Reports distance, speed tracking, energies at
// the wheels and the battery, regeneration, the gearbox losses per source and class with their shares, the mean
// output torque and speed, the oil temperatures, the energy balance and the energy-loss classification.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "models/cli/command_table.h"

namespace edrive {
class WarningLog;
}

namespace edrive::cli {

struct CycleCommandOptions {
  std::string model;                 // gearbox data file (default: models/erad2450/erad2450.json)
  std::string cycle = "wltc";        // wltc | nedc | CSV file (time_s, speed_kmh[, slope_pct])
  std::string gearbox = "physical";  // physical | map
  std::string loss_table;            // map-based: table CSV (empty: generated from the model)
  double ambient_C = 25.0;           // ambient and start temperature
  double interval_s = 0.5;           // output interval
  std::string out;                   // traces CSV
  std::string classification;        // classification CSV (long format)
  std::string json;
  std::string plots;
  bool rigid_wheels = false;         // rear wheels without slip (RigidWheel) instead of the default tyres with slip
  std::vector<std::string> set;      // NAME=VALUE parameter overrides
  double rtol = 0.0;                 // > 0: solver relative tolerance (default 1e-5)
  double atol = 0.0;                 // > 0: solver absolute tolerance per nominal scale
  int max_order = 0;                 // > 0: highest BDF order (default: the vehicle options)
  bool quiet = false;                // only the one-line summary
};

int run_cycle(const CycleCommandOptions& o, std::ostream& os, WarningLog* outer = nullptr);

void add_cycle_command(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
