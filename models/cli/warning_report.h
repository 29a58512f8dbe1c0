// The warnings of one command's run: the warning logs of every model it ran (lib/warning_log.h), merged, and
// shown once at the end of the run and in its --json summary.
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

#include "lib/warning_log.h"

namespace edrive::cli {

// "warning (at 22 of 136 operating points, first at ...): <source>: <message>", one line per distinct warning,
// on stderr, after `report` (the command's output) is flushed so the warnings follow it. On stderr whatever
// --quiet says: stdout stays the results only (for pipes), and a model used outside its validity range is
// never silent.
void print_warnings(const WarningLog& log, std::ostream& report);

// [{"source", "message", "count", "of", "occasion": "operating point" | "output time", "first"}] (empty: none).
nlohmann::json warnings_json(const WarningLog& log);

// A command run inside another (the demo) hands its warnings to `outer`, which shows them once at its end; a
// command run on its own prints them.
inline void finish_warnings(const WarningLog& run, WarningLog* outer, std::ostream& os) {
  if (outer != nullptr)
    outer->merge(run);
  else
    print_warnings(run, os);
}

}  // namespace edrive::cli
