// libFuzzer harness: any bytes as a gearbox data file, read by gearbox::read_gearbox_spec and, if accepted, built
// into a model by gearbox::build_gearbox (the shafts, gear pairs, statics, bearings, seals and churning the file
// describes). It stops short of GearboxBench: the bench needs solver/transient_solver.cpp, which clang-14 cannot
// compile (a lambda capturing a structured binding, C++20 accepted from clang 16). The builder's own checks answer
// with an edrive::Error; anything else (another exception type escaping, a crash, a sanitizer report, a hang) is a
// finding.
#include <cstddef>
#include <cstdint>

#include "lib/error.h"
#include "lib/model.h"
#include "models/gearbox/gearbox_builder.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edrive::fuzz::InputFile file("gearbox.json");
  try {
    const edrive::gearbox::GearboxSpec spec = edrive::gearbox::read_gearbox_spec(file.write(data, size));
    edrive::Model model("fuzz");
    edrive::gearbox::build_gearbox(model.add_subsystem("gearbox"), spec);
  } catch (const edrive::Error&) {
  }
  return 0;
}
