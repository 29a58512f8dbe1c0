// libFuzzer harness: any bytes as the text of a NAME=VALUE option for cli::parse_name_value. An edrive::Error is
// the expected answer to bad input; an accepted one must split as documented (a non-empty NAME before the first
// '=', a finite VALUE), else the harness traps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "lib/error.h"
#include "models/cli/cli_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto [name, value] = edrive::cli::parse_name_value(text, "--set");
    if (name.empty() || name != text.substr(0, text.find('=')) || !std::isfinite(value)) __builtin_trap();
  } catch (const edrive::Error&) {
  }
  return 0;
}
