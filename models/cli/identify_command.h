// `edrive identify` (fits the thermal network's heat-transfer coefficients, optionally the heat capacities, to
// measured bench runs; leave-one-run-out validation) and `edrive synthesize-run` (a synthetic measured run
// with known coefficients and seeded noise, to test the identification and plan experiments).
// docs/thermal-identification.md.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "models/cli/command_table.h"

namespace edrive::cli {

struct IdentifyCommandOptions {
  std::vector<std::string> runs;  // bench run CSVs with oil_temp_C
  std::string model;              // gearbox data file (default: the eRAD2450)
  std::string params = "alpha";   // alpha | alpha+mass | comma-separated parameter names
  std::vector<double> start;      // start values in the order of the parameters (default: the data file's)
  unsigned seed = 1;
  int starts = 4;
  double sigma_C = 0.5;
  double ambient_C = 15.0;
  bool validate = true;           // leave one run out when there are two or more runs
  std::string json;
};

int run_identify(const IdentifyCommandOptions& o, std::ostream& os);

struct SynthesizeRunOptions {
  std::string out;
  std::string json;  // summary: the programme, the noise, the true coefficients
  std::string model;
  double torque_scale = 1.0, speed_scale = 1.0, ambient_C = 15.0;
  int cycles = 2;
  double noise_C = 0.5;
  unsigned seed = 1;
  std::vector<double> alpha;  // steel->oil, oil->housing, housing->ambient [W/(m2 K)] (default: the data file's)
};

int run_synthesize_run(const SynthesizeRunOptions& o, std::ostream& os);

void add_identify_commands(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
