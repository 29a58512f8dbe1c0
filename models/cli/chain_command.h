// `edrive chain`: the core's torsional-chain demo model (models/examples/torsional_chain.h), simulated with
// IDA + KLU, with its energy balance checked (input work = stored energy + heat).
#pragma once

#include <ostream>
#include <string>

#include "models/cli/command_table.h"

namespace edrive::cli {

struct ChainOptions {
  int n = 10;
  double stop_s = 1.0;
  double interval_s = 0.01;
  std::string out_csv;
  std::string json;
};

int run_chain(const ChainOptions& o, std::ostream& os);

void add_chain_command(CLI::App& app, CommandTable& table);

}  // namespace edrive::cli
