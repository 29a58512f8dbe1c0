// libFuzzer harness: any bytes as a measured loss map for analysis::read_measured_map. An edrive::Error is the
// expected answer to bad input; a map it accepts must hold what its checks promise (speed and loss > 0, oil
// temperature in range, sigma > 0), else the harness traps.
#include <cstddef>
#include <cstdint>

#include "lib/error.h"
#include "models/analysis/operating_point.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {
bool as_promised(const edrive::analysis::MeasuredPoint& p) {
  return p.op.output_speed_rpm > 0.0 && p.loss_W > 0.0 && p.op.output_torque_Nm >= 0.0 && p.op.oil_temp_C >= -40.0 &&
         p.op.oil_temp_C <= 200.0 && (!p.sigma_W || *p.sigma_W > 0.0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const edrive::fuzz::InputFile file("measured.csv");
  try {
    const auto map = edrive::analysis::read_measured_map(file.write(data, size));
    if (map.points.empty()) __builtin_trap();
    for (const auto& p : map.points)
      if (!as_promised(p)) __builtin_trap();
  } catch (const edrive::Error&) {
  }
  return 0;
}
