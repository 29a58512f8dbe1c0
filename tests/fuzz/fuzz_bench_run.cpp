// libFuzzer harness: any bytes as a bench temperature run for thermal::read_bench_run. An edrive::Error is the
// expected answer to bad input. A run it accepts must survive a round trip: write_bench_run's file is read back
// (the reader accepts what the writer writes), else the harness traps.
#include <cstddef>
#include <cstdint>

#include "lib/error.h"
#include "models/thermal/bench_run.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edrive::fuzz::InputFile file("run.csv");
  static const edrive::fuzz::InputFile copy("run_written.csv");
  edrive::thermal::BenchRun run;
  try {
    run = edrive::thermal::read_bench_run(file.write(data, size));
  } catch (const edrive::Error&) {
    return 0;
  }
  try {
    edrive::thermal::write_bench_run(run, copy.path());
    const auto again = edrive::thermal::read_bench_run(copy.path());
    if (again.time_s != run.time_s || again.input_torque_Nm != run.input_torque_Nm) __builtin_trap();
  } catch (const edrive::Error&) {
    __builtin_trap();  // the reader refuses what the writer wrote
  }
  return 0;
}
