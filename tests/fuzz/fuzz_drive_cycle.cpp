// libFuzzer harness: any bytes as a drive-cycle CSV for vehicle::read_drive_cycle, then the quantities the
// vehicle model derives from an accepted cycle (under the sanitizers). An edrive::Error is the expected answer to
// bad input; anything else escaping, a crash, a sanitizer report or a hang is a finding.
#include <cstddef>
#include <cstdint>

#include "lib/error.h"
#include "models/vehicle/drive_cycle.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edrive::fuzz::InputFile file("cycle.csv");
  try {
    const auto cycle = edrive::vehicle::read_drive_cycle(file.write(data, size));
    if (cycle.time_s.size() < 2 || cycle.speed_kmh.size() != cycle.time_s.size()) __builtin_trap();  // the documented checks
    volatile double sink = cycle.distance_km() + cycle.mean_speed_kmh() + cycle.min_sample_interval_s();
    for (double a : cycle.acceleration_m_s2()) sink = sink + a;
  } catch (const edrive::Error&) {
  }
  return 0;
}
