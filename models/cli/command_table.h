// The tool's one dispatch pattern: every subcommand registers how it runs; main parses and runs the one given.
// Every command has `--quiet`: a command with a short report of its own binds it to its options (add_with_quiet);
// for the others the table adds it, and it silences their standard output (errors still go to stderr).
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <vector>

#include <CLI/CLI.hpp>

namespace edrive::cli {

class CommandTable {
 public:
  using Run = std::function<int(std::ostream& os)>;

  // A command without a short report: the table's --quiet sends its output nowhere.
  void add(CLI::App* command, Run run);
  // A command that has bound --quiet itself (a one-line or table-free report).
  void add_with_quiet(CLI::App* command, Run run);

  // Runs the parsed command on `os`; returns its exit code (-1: none parsed).
  int run_parsed(std::ostream& os) const;

 private:
  struct Entry {
    CLI::App* command;
    Run run;
    std::shared_ptr<bool> silence;  // null: the command handles --quiet
  };
  std::vector<Entry> entries_;
};

}  // namespace edrive::cli
