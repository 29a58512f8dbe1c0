#include "models/diagnose/synthetic_measurement.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "lib/units.h"
#include "models/diagnose/gearbox_diagnosis.h"

namespace edrive::diagnose {

double NoiseModel::sigma_W(double P_W, double w_in, double w_out) const {
  const double a = relative * P_W, b = input_flange_N_m * w_in, c = output_flange_N_m * w_out;
  return std::sqrt(a * a + b * b + c * c);
}

analysis::MeasuredMap synthetic_measurement(gearbox::GearboxBench& bench, const SyntheticOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<analysis::OperatingPoint> ops = o.grid.points();
  // Drop cells (a cell is one torque x speed x temperature point) at random.
  const auto n_drop = static_cast<std::size_t>(std::lround(o.drop_fraction * static_cast<double>(ops.size())));
  std::vector<std::size_t> idx(ops.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::shuffle(idx.begin(), idx.end(), rng);
  std::vector<bool> keep(ops.size(), true);
  for (std::size_t k = 0; k < n_drop && k < idx.size(); ++k) keep[idx[k]] = false;

  std::vector<std::string> ids;
  std::vector<double> betas;
  for (const auto& [id, b] : o.hidden) {
    ids.push_back(id);
    betas.push_back(b);
  }
  set_effects(bench, ids, betas);
  std::normal_distribution<double> N(0.0, 1.0);
  analysis::MeasuredMap m;
  m.source = "synthetic";
  int line = 2;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    if (!keep[i]) continue;
    const analysis::MapPoint p = bench.solve(ops[i]);
    double truth = p.loss_W;
    if (o.bump.on && std::abs(ops[i].oil_temp_C - o.bump.temp_C) < 1e-9) {
      const double x = std::log(ops[i].output_speed_rpm / o.bump.speed_rpm) / o.bump.width_ln;
      truth += o.bump.amplitude * p.loss_W * std::exp(-0.5 * x * x);
    }
    const double w_in = units::rpm_to_rad_s(p.input_speed_rpm), w_out = units::rpm_to_rad_s(ops[i].output_speed_rpm);
    const double measured = truth * (1.0 + o.noise.relative * N(rng)) + o.noise.input_flange_N_m * w_in * N(rng) +
                            o.noise.output_flange_N_m * w_out * N(rng);
    analysis::MeasuredPoint mp;
    mp.op = ops[i];
    mp.loss_W = std::max(measured, 1e-3 * truth);
    // sigma from the measured loss, as the command line derives it for a measured map without a sigma column
    // (models/cli/diagnose_command.cpp apply_noise_model): the tests see what users see.
    mp.sigma_W = o.noise.sigma_W(mp.loss_W, w_in, w_out);
    mp.line = line++;
    m.points.push_back(mp);
  }
  set_effects(bench, ids, std::vector<double>(ids.size(), 0.0));
  return m;
}

}  // namespace edrive::diagnose
