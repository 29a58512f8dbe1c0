// A driving cycle: target speed over time, optionally a road gradient (issue 7 item 3). CSV columns time_s,
// speed_kmh and an optional slope_pct (100 tan(alpha), uphill positive). Bundled cycles (models/cycles/):
// "wltc" = WLTC class 3b (UN GTR No. 15 Annex 1; EU 2017/1151 Annex XXI Sub-Annex 1), "nedc" = NEDC (UN ECE R83
// Annex 4a). Every problem names the file and line.
#pragma once

#include <string>
#include <vector>

namespace edrive::vehicle {

struct DriveCycle {
  std::string name;    // "wltc", "nedc", or the file name
  std::string source;  // file it was read from (or a description)
  std::vector<double> time_s;
  std::vector<double> speed_kmh;
  std::vector<double> slope_pct;  // empty: flat road
  bool has_slope() const { return !slope_pct.empty(); }
  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
  // Shortest interval between two samples [s] (0 with fewer than two samples).
  double min_sample_interval_s() const;
  // Distance by the trapezoid rule on the samples [km] (the figure the regulations' tables integrate to).
  double distance_km() const;
  double max_speed_kmh() const;
  // Mean speed over the whole duration including stops [km/h] (= distance / duration).
  double mean_speed_kmh() const;
  // Target speed [m/s] and its time derivative by central differences (one-sided at the ends) [m/s2], at the
  // samples: the driver's anticipation input a_ref.
  std::vector<double> speed_m_s() const;
  std::vector<double> acceleration_m_s2() const;
};

// Reads and validates a cycle CSV. Checks: columns time_s and speed_kmh present, at least two rows, finite
// numbers (no NaN/inf), strictly increasing time, speed >= 0, |slope| <= 100 %. Throws InputError
// "<file>:<line>: ...".
DriveCycle read_drive_cycle(const std::string& path);
// The same checks on a cycle built in code; `what` names it in errors.
void validate_drive_cycle(const DriveCycle& cycle, const std::string& what);
// "wltc" / "wltc3b" / "nedc" -> the bundled file under models_dir/cycles/, anything else is a file path.
std::string resolve_cycle_path(const std::string& name_or_file, const std::string& models_dir);
// resolve_cycle_path + read_drive_cycle, with the short name kept as DriveCycle::name.
DriveCycle load_drive_cycle(const std::string& name_or_file, const std::string& models_dir);
// A constant-speed trace (for cruise checks): `speed_kmh` from 0 to `duration_s`, constant slope.
DriveCycle constant_speed_cycle(double speed_kmh, double duration_s, double slope_pct = 0.0);

}  // namespace edrive::vehicle
