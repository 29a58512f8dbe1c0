#include "models/vehicle/cycle_signals.h"

#include <vector>

namespace edrive::vehicle {

CycleSignals add_cycle_signals(System& scope, const DriveCycle& cycle) {
  // C1 cubic Hermite interpolation (slopes = the central differences, i.e. the a_ref samples): with linear
  // interpolation of the 1 Hz samples v_ref has a kink and a_ref a slope jump every second, each of which
  // kicks the drive line's ~10 Hz torsional mode and restarts IDAS at low order. The Hermite integral over the
  // cycle equals the trapezoid distance up to end terms; the spline may dip < 0.1 m/s below 0 before a start.
  CycleSignals out;
  out.v_ref = &scope.add<TimeTable>("v_ref", cycle.time_s, cycle.speed_m_s(), "m/s", Interpolation::CubicHermite);
  out.a_ref = &scope.add<TimeTable>("a_ref", cycle.time_s, cycle.acceleration_m_s2(), "m/s2", Interpolation::CubicHermite);
  const std::vector<double> slope = cycle.has_slope() ? cycle.slope_pct : std::vector<double>(cycle.time_s.size(), 0.0);
  out.slope = &scope.add<TimeTable>("slope", cycle.time_s, slope, "1");
  return out;
}

}  // namespace edrive::vehicle
