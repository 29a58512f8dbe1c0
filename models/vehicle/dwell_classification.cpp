#include "models/vehicle/dwell_classification.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::vehicle {

namespace {
std::vector<std::vector<double>> zeros(int a, int b) {
  return std::vector<std::vector<double>>(static_cast<std::size_t>(a), std::vector<double>(static_cast<std::size_t>(b), 0.0));
}

std::vector<double> edges(double max_value, int n) {
  const double top = std::max(100.0, std::ceil(max_value / 100.0) * 100.0);
  std::vector<double> e(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) e[static_cast<std::size_t>(k)] = top * k / n;
  return e;
}

std::size_t bin(double x, const std::vector<double>& e) {
  const double w = e[1] - e[0];
  const long k = static_cast<long>(std::floor(std::max(x, 0.0) / w));
  return static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(e.size()) - 2));
}
}  // namespace

double DwellClassification::total_Wh(const std::string& loss_class) const {
  double s = 0.0;
  for (const DwellMatrix* m : {&drive, &coast}) {
    auto it = m->energy_Wh.find(loss_class);
    if (it == m->energy_Wh.end()) continue;
    for (const auto& row : it->second)
      for (double x : row) s += x;
  }
  return s;
}

DwellClassification classify_dwell(const std::vector<double>& time_s, const std::vector<double>& torque_out_Nm,
                                   const std::vector<double>& speed_out_rpm,
                                   const std::map<std::string, std::vector<double>>& losses_W, int n_torque, int n_speed) {
  const std::size_t n = time_s.size();
  if (torque_out_Nm.size() != n || speed_out_rpm.size() != n)
    throw InputError(fmt::format("dwell classification: {} times, {} torques, {} speeds", n, torque_out_Nm.size(), speed_out_rpm.size()));
  for (const auto& [cls, trace] : losses_W)
    if (trace.size() != n) throw InputError(fmt::format("dwell classification: loss class '{}' has {} samples for {} times", cls, trace.size(), n));
  if (n_torque < 1 || n_speed < 1) throw InputError("dwell classification: at least one class per axis");
  DwellClassification d;
  d.n_torque = n_torque;
  d.n_speed = n_speed;
  double t_max = 0.0, n_max = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    t_max = std::max(t_max, std::abs(torque_out_Nm[s]));
    n_max = std::max(n_max, speed_out_rpm[s]);
  }
  d.torque_edges_Nm = edges(t_max, n_torque);
  d.speed_edges_rpm = edges(n_max, n_speed);
  for (DwellMatrix* m : {&d.drive, &d.coast}) {
    m->time_s = zeros(n_torque, n_speed);
    for (const auto& [cls, trace] : losses_W) m->energy_Wh[cls] = zeros(n_torque, n_speed);
  }
  // Weight of each sample in the trapezoid rule: half of each adjacent interval.
  for (std::size_t s = 0; s < n; ++s) {
    double w = 0.0;
    if (s > 0) w += 0.5 * (time_s[s] - time_s[s - 1]);
    if (s + 1 < n) w += 0.5 * (time_s[s + 1] - time_s[s]);
    const bool drive = torque_out_Nm[s] * (speed_out_rpm[s] >= 0.0 ? 1.0 : -1.0) >= 0.0;
    DwellMatrix& m = drive ? d.drive : d.coast;
    const std::size_t i = bin(std::abs(torque_out_Nm[s]), d.torque_edges_Nm), j = bin(speed_out_rpm[s], d.speed_edges_rpm);
    m.time_s[i][j] += w;
    for (const auto& [cls, trace] : losses_W) m.energy_Wh[cls][i][j] += trace[s] * w / 3600.0;
  }
  return d;
}

}  // namespace edrive::vehicle
