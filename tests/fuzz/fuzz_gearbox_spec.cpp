// libFuzzer harness: any bytes as a gearbox data file for gearbox::read_gearbox_spec. An edrive::Error is the
// expected answer to bad input; anything else (another exception type escaping, a crash, a sanitizer report, a
// hang) is a finding.
#include <cstddef>
#include <cstdint>

#include "lib/error.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edrive::fuzz::InputFile file("gearbox.json");
  try {
    edrive::gearbox::read_gearbox_spec(file.write(data, size));
  } catch (const edrive::Error&) {
  }
  return 0;
}
