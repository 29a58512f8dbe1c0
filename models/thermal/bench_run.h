// A bench temperature run: the time series a thermal bench simulation is driven by and compared with
// (issue 6). CSV columns: time_s, input_torque_Nm, output_speed_rpm, optional ambient_C and oil_temp_C
// (the measured oil temperature). Every problem names the file and line.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace edrive::thermal {

struct BenchRun {
  std::string source;  // file it was read from (or a description)
  std::vector<double> time_s;
  std::vector<double> input_torque_Nm;
  std::vector<double> output_speed_rpm;
  std::vector<double> ambient_C;   // empty: a constant ambient (ThermalBenchOptions::ambient_C)
  std::vector<double> oil_temp_C;  // empty: no measurement
  bool has_ambient() const { return !ambient_C.empty(); }
  bool has_measured_oil() const { return !oil_temp_C.empty(); }
  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
};

// Reads and validates a run: at least two rows, strictly increasing time, finite numbers, speed >= 0, oil and
// ambient temperatures within -60..250 degC. Throws InputError "<file>:<line>: ...".
BenchRun read_bench_run(const std::string& path);
// Writes a run in the same format (the optional columns only when present). Throws InputError naming the path.
void write_bench_run(const BenchRun& run, const std::string& path);
// The same checks on a run built in code; `what` names it in errors.
void validate_bench_run(const BenchRun& run, const std::string& what);

}  // namespace edrive::thermal
