#include "models/vehicle/drive_cycle.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "lib/csv_table.h"
#include "lib/error.h"

namespace edrive::vehicle {

namespace {
constexpr double kKmhToMs = 1.0 / 3.6;  // 1 km/h = 1000 m / 3600 s

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// "<what>:<line>: " for a row, or "<what>: " for a cycle built in code.
std::string where(const std::string& what, const std::vector<int>* lines, std::size_t row) {
  if (lines) return fmt::format("{}:{}: ", what, (*lines)[row]);
  return fmt::format("{}: sample {}: ", what, row);
}

void validate(const DriveCycle& c, const std::string& what, const std::vector<int>* lines) {
  const std::size_t n = c.time_s.size();
  if (n < 2) throw InputError(fmt::format("{}: a driving cycle needs at least two rows, it has {}", what, n));
  if (c.speed_kmh.size() != n)
    throw InputError(fmt::format("{}: {} speeds for {} times", what, c.speed_kmh.size(), n));
  if (c.has_slope() && c.slope_pct.size() != n)
    throw InputError(fmt::format("{}: {} slopes for {} times", what, c.slope_pct.size(), n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(c.time_s[i])) throw InputError(where(what, lines, i) + fmt::format("time_s is not finite ({})", c.time_s[i]));
    if (!std::isfinite(c.speed_kmh[i]))
      throw InputError(where(what, lines, i) + fmt::format("speed_kmh is not finite ({})", c.speed_kmh[i]));
    if (c.speed_kmh[i] < 0.0)
      throw InputError(where(what, lines, i) + fmt::format("speed_kmh is negative ({}); a cycle runs forwards", c.speed_kmh[i]));
    if (c.has_slope()) {
      if (!std::isfinite(c.slope_pct[i]))
        throw InputError(where(what, lines, i) + fmt::format("slope_pct is not finite ({})", c.slope_pct[i]));
      if (std::abs(c.slope_pct[i]) > 100.0)
        throw InputError(where(what, lines, i) + fmt::format("slope_pct {} is outside -100..100 %", c.slope_pct[i]));
    }
    if (i > 0 && !(c.time_s[i] > c.time_s[i - 1]))
      throw InputError(where(what, lines, i) +
                       fmt::format("time_s {} does not increase (previous row {}): the rows must be sorted by time", c.time_s[i],
                                   c.time_s[i - 1]));
  }
}
}  // namespace

double DriveCycle::distance_km() const {
  double x = 0.0;
  for (std::size_t i = 1; i < time_s.size(); ++i)
    x += 0.5 * (speed_kmh[i] + speed_kmh[i - 1]) * kKmhToMs * (time_s[i] - time_s[i - 1]);
  return x / 1000.0;
}

double DriveCycle::max_speed_kmh() const {
  return speed_kmh.empty() ? 0.0 : *std::max_element(speed_kmh.begin(), speed_kmh.end());
}

double DriveCycle::mean_speed_kmh() const { return duration_s() > 0.0 ? distance_km() * 3600.0 / duration_s() : 0.0; }

std::vector<double> DriveCycle::speed_m_s() const {
  std::vector<double> v(speed_kmh.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = speed_kmh[i] * kKmhToMs;
  return v;
}

std::vector<double> DriveCycle::acceleration_m_s2() const {
  const auto v = speed_m_s();
  const std::size_t n = v.size();
  std::vector<double> a(n, 0.0);
  if (n < 2) return a;
  a.front() = (v[1] - v[0]) / (time_s[1] - time_s[0]);
  a.back() = (v[n - 1] - v[n - 2]) / (time_s[n - 1] - time_s[n - 2]);
  for (std::size_t i = 1; i + 1 < n; ++i) a[i] = (v[i + 1] - v[i - 1]) / (time_s[i + 1] - time_s[i - 1]);
  return a;
}

void validate_drive_cycle(const DriveCycle& cycle, const std::string& what) { validate(cycle, what, nullptr); }

DriveCycle read_drive_cycle(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  for (const char* col : {"time_s", "speed_kmh"})
    if (!t.has_column(col)) {
      std::string have;
      for (const auto& h : t.header()) have += (have.empty() ? "" : ", ") + h;
      throw InputError(fmt::format("{}:1: missing column '{}' (a cycle needs time_s, speed_kmh and optionally slope_pct; "
                                   "the header has: {})",
                                   path, col, have));
    }
  DriveCycle c;
  c.source = path;
  c.name = std::filesystem::path(path).filename().string();
  const int it = t.column("time_s"), iv = t.column("speed_kmh");
  const int is = t.has_column("slope_pct") ? t.column("slope_pct") : -1;
  std::vector<int> lines;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    c.time_s.push_back(t.number(r, it));
    c.speed_kmh.push_back(t.number(r, iv));
    if (is >= 0) c.slope_pct.push_back(t.number(r, is));
    lines.push_back(t.line(r));
  }
  validate(c, path, &lines);
  return c;
}

std::string resolve_cycle_path(const std::string& name_or_file, const std::string& models_dir) {
  const std::string n = lower(name_or_file);
  if (n == "wltc" || n == "wltc3b" || n == "wltc_class3b") return models_dir + "/cycles/wltc_class3b.csv";
  if (n == "nedc") return models_dir + "/cycles/nedc.csv";
  return name_or_file;
}

DriveCycle load_drive_cycle(const std::string& name_or_file, const std::string& models_dir) {
  const std::string path = resolve_cycle_path(name_or_file, models_dir);
  DriveCycle c = read_drive_cycle(path);
  if (path != name_or_file) c.name = lower(name_or_file) == "nedc" ? "nedc" : "wltc";
  return c;
}

double DriveCycle::min_sample_interval_s() const {
  double dt = 0.0;
  for (std::size_t k = 1; k < time_s.size(); ++k) {
    const double d = time_s[k] - time_s[k - 1];
    if (k == 1 || d < dt) dt = d;
  }
  return dt;
}

DriveCycle constant_speed_cycle(double speed_kmh, double duration_s, double slope_pct) {
  DriveCycle c;
  c.name = fmt::format("cruise {:g} km/h, {:g} %", speed_kmh, slope_pct);
  c.source = c.name;
  c.time_s = {0.0, duration_s};
  c.speed_kmh = {speed_kmh, speed_kmh};
  c.slope_pct = {slope_pct, slope_pct};
  validate_drive_cycle(c, c.name);
  return c;
}

}  // namespace edrive::vehicle
