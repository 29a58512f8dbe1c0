#include "models/cli/command_table.h"

namespace edrive::cli {

void CommandTable::add(CLI::App* command, Run run) {
  auto silence = std::make_shared<bool>(false);
  command->add_flag("--quiet", *silence, "nothing on stdout (model warnings and errors still on stderr)");
  entries_.push_back({command, std::move(run), silence});
}

void CommandTable::add_with_quiet(CLI::App* command, Run run) { entries_.push_back({command, std::move(run), nullptr}); }

int CommandTable::run_parsed(std::ostream& os) const {
  for (const Entry& e : entries_) {
    if (!e.command->parsed()) continue;
    if (e.silence && *e.silence) {
      std::ostream nowhere(nullptr);  // no buffer: every write is dropped
      return e.run(nowhere);
    }
    return e.run(os);
  }
  return -1;
}

}  // namespace edrive::cli
