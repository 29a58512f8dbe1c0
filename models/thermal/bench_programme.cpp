#include "models/thermal/bench_programme.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::thermal {

const std::vector<ProgrammeStep>& reference_programme_cycle() {
  // A warm-up programme over the measured map's speed range (110-900 rpm output): the load rises in steps,
  // the fast points come after the heavy ones, and each cycle ends with a short light-load spell. Dwell times
  // of 100-250 s are long against the mechanical dynamics and short against the thermal time constants
  // (~100 s steel -> oil, ~1000 s for the whole box), as on a real warm-up run.
  static const std::vector<ProgrammeStep> steps = {
      {150.0, 186.0, 42.0},  {200.0, 315.0, 84.0},  {200.0, 532.0, 105.0}, {200.0, 532.0, 175.0},
      {150.0, 315.0, 210.0}, {250.0, 700.0, 112.0}, {200.0, 900.0, 70.0},  {200.0, 900.0, 28.0},
      {150.0, 110.0, 14.0},
  };
  return steps;
}

BenchRun bench_programme(const ProgrammeOptions& o) {
  if (o.cycles < 1) throw InputError(fmt::format("bench programme: cycles must be >= 1 (got {})", o.cycles));
  if (!(o.sample_s > 0.0) || !(o.ramp_s >= 0.0))
    throw InputError("bench programme: sample_s must be > 0 and ramp_s >= 0");
  if (!(o.torque_scale >= 0.0) || !(o.speed_scale >= 0.0)) throw InputError("bench programme: scales must be >= 0");
  const auto& cycle = reference_programme_cycle();
  // Breakpoints (t, n, T): each step starts with a ramp from the previous point.
  std::vector<double> bt, bn, bT;
  double t = 0.0;
  // The recording starts with the bench already at the first point (the box is brought up to speed cold,
  // in a few seconds, before logging starts), so both cycles are identical.
  bt.push_back(0.0);
  bn.push_back(cycle.front().output_speed_rpm * o.speed_scale);
  bT.push_back(cycle.front().input_torque_Nm * o.torque_scale);
  for (int c = 0; c < o.cycles; ++c) {
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      const auto& s = cycle[k];
      const double n = s.output_speed_rpm * o.speed_scale, T = s.input_torque_Nm * o.torque_scale;
      const double ramp = std::min(o.ramp_s, 0.5 * s.dwell_s);
      bt.push_back(t + ramp);
      bn.push_back(n);
      bT.push_back(T);
      t += s.dwell_s;
      bt.push_back(t);
      bn.push_back(n);
      bT.push_back(T);
    }
  }
  // Sample the piecewise-linear programme.
  BenchRun run;
  run.source = "bench programme (models/thermal/bench_programme.cpp)";
  std::size_t k = 0;
  const int n_samples = static_cast<int>(std::floor(t / o.sample_s + 1e-9));
  for (int i = 0; i <= n_samples; ++i) {
    const double ti = i * o.sample_s;
    while (k + 1 < bt.size() - 1 && bt[k + 1] < ti) ++k;
    const double a = bt[k + 1] > bt[k] ? std::clamp((ti - bt[k]) / (bt[k + 1] - bt[k]), 0.0, 1.0) : 1.0;
    run.time_s.push_back(ti);
    run.output_speed_rpm.push_back(bn[k] + a * (bn[k + 1] - bn[k]));
    run.input_torque_Nm.push_back(bT[k] + a * (bT[k + 1] - bT[k]));
    run.ambient_C.push_back(o.ambient_C);
  }
  validate_bench_run(run, run.source);
  return run;
}

}  // namespace edrive::thermal
