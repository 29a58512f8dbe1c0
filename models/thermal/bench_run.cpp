#include "models/thermal/bench_run.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "lib/csv_table.h"
#include "lib/error.h"

namespace edrive::thermal {

namespace {
std::string where(const std::string& source, int line) {
  return line > 0 ? fmt::format("{}:{}", source, line) : source;
}

// One pass of checks; `line_of(i)` gives the file line of sample i (0 when built in code).
template <class LineOf>
void check(const BenchRun& r, const std::string& what, LineOf line_of) {
  const std::size_t n = r.time_s.size();
  if (n < 2) throw InputError(fmt::format("{}: a bench run needs at least two samples (got {})", what, n));
  if (r.input_torque_Nm.size() != n || r.output_speed_rpm.size() != n ||
      (r.has_ambient() && r.ambient_C.size() != n) || (r.has_measured_oil() && r.oil_temp_C.size() != n))
    throw InputError(fmt::format("{}: columns of different length", what));
  auto finite = [&](double x, std::size_t i, const char* col) {
    if (!std::isfinite(x))
      throw InputError(fmt::format("{}: column '{}': value is not finite ({})", where(what, line_of(i)), col, x));
  };
  for (std::size_t i = 0; i < n; ++i) {
    finite(r.time_s[i], i, "time_s");
    finite(r.input_torque_Nm[i], i, "input_torque_Nm");
    finite(r.output_speed_rpm[i], i, "output_speed_rpm");
    if (i > 0 && !(r.time_s[i] > r.time_s[i - 1]))
      throw InputError(fmt::format("{}: column 'time_s': time must increase strictly ({} after {})", where(what, line_of(i)),
                                   r.time_s[i], r.time_s[i - 1]));
    if (r.output_speed_rpm[i] < 0.0)
      throw InputError(fmt::format("{}: column 'output_speed_rpm': speed must be >= 0 (got {}; a bench run turns one way)",
                                   where(what, line_of(i)), r.output_speed_rpm[i]));
    if (r.has_ambient()) {
      finite(r.ambient_C[i], i, "ambient_C");
      if (r.ambient_C[i] < -60.0 || r.ambient_C[i] > 250.0)
        throw InputError(fmt::format("{}: column 'ambient_C': {} degC is outside -60..250 degC", where(what, line_of(i)), r.ambient_C[i]));
    }
    if (r.has_measured_oil()) {
      finite(r.oil_temp_C[i], i, "oil_temp_C");
      if (r.oil_temp_C[i] < -60.0 || r.oil_temp_C[i] > 250.0)
        throw InputError(fmt::format("{}: column 'oil_temp_C': {} degC is outside -60..250 degC", where(what, line_of(i)), r.oil_temp_C[i]));
    }
  }
}
}  // namespace

void validate_bench_run(const BenchRun& run, const std::string& what) {
  check(run, what, [](std::size_t) { return 0; });
}

BenchRun read_bench_run(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  BenchRun r;
  r.source = path;
  const int c_t = t.column("time_s"), c_tq = t.column("input_torque_Nm"), c_n = t.column("output_speed_rpm");
  const int c_amb = t.has_column("ambient_C") ? t.column("ambient_C") : -1;
  const int c_oil = t.has_column("oil_temp_C") ? t.column("oil_temp_C") : -1;
  for (std::size_t i = 0; i < t.num_rows(); ++i) {
    r.time_s.push_back(t.number(i, c_t));
    r.input_torque_Nm.push_back(t.number(i, c_tq));
    r.output_speed_rpm.push_back(t.number(i, c_n));
    if (c_amb >= 0) r.ambient_C.push_back(t.number(i, c_amb));
    if (c_oil >= 0) r.oil_temp_C.push_back(t.number(i, c_oil));
  }
  check(r, path, [&t](std::size_t i) { return t.line(i); });
  return r;
}

void write_bench_run(const BenchRun& run, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(fmt::format("{}: cannot open for writing", path));
  out << "time_s,input_torque_Nm,output_speed_rpm";
  if (run.has_ambient()) out << ",ambient_C";
  if (run.has_measured_oil()) out << ",oil_temp_C";
  out << "\n";
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    out << fmt::format("{},{},{}", run.time_s[i], run.input_torque_Nm[i], run.output_speed_rpm[i]);
    if (run.has_ambient()) out << fmt::format(",{}", run.ambient_C[i]);
    if (run.has_measured_oil()) out << fmt::format(",{:.4f}", run.oil_temp_C[i]);
    out << "\n";
  }
  if (!out) throw InputError(fmt::format("{}: write failed", path));
}

}  // namespace edrive::thermal
