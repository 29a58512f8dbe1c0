#include "models/thermal/synthetic_run.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/thermal/thermal_identification.h"

namespace edrive::thermal {

std::vector<double> seeded_normal(std::size_t n, unsigned seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), 0x7468726du, 0x9e3779b9u};  // "thrm": a stream of its own
  std::mt19937_64 rng(seq);
  // Uniform in (0, 1] from the top 53 bits.
  auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; };
  const double two_pi = 6.283185307179586476925287;
  std::vector<double> z;
  z.reserve(n + 1);
  while (z.size() < n) {
    const double u1 = uniform(), u2 = uniform();
    const double rad = std::sqrt(-2.0 * std::log(u1));
    z.push_back(rad * std::cos(two_pi * u2));
    z.push_back(rad * std::sin(two_pi * u2));
  }
  z.resize(n);
  return z;
}

SyntheticRun synthesize_run(const gearbox::GearboxSpec& spec, const BenchRun& inputs, const SyntheticRunOptions& options) {
  const auto t_wall = std::chrono::steady_clock::now();
  if (!(options.noise_sigma_C >= 0.0) || !std::isfinite(options.noise_sigma_C))
    throw InputError(fmt::format("synthetic run: the noise sigma must be finite and >= 0 (got {})", options.noise_sigma_C));
  BenchRun in = inputs;
  in.oil_temp_C.clear();  // the start is the ambient at t0, not a previous measurement
  ThermalBenchOptions bo = options.bench;
  bo.sensitivity_params.clear();
  ThermalBench bench(spec, in, bo);
  for (const auto& [name, value] : options.true_params) {
    if (!(value > 0.0) || !std::isfinite(value))
      throw InputError(fmt::format("synthetic run: parameter '{}' must be finite and positive (got {})", name, value));
    bench.set_parameter(resolve_fit_parameter(bench, name), value);
  }
  const ThermalRunResult r = bench.simulate();
  SyntheticRun out;
  out.exact_oil_C = r.temperature("oil");
  if (out.exact_oil_C.size() != in.time_s.size())
    throw ModelError(fmt::format("synthetic run: {} simulated samples for {} run samples", out.exact_oil_C.size(), in.time_s.size()));
  const std::vector<double> z = seeded_normal(in.time_s.size(), options.seed);
  out.run = in;
  out.run.oil_temp_C.resize(in.time_s.size());
  for (std::size_t i = 0; i < z.size(); ++i) out.run.oil_temp_C[i] = out.exact_oil_C[i] + options.noise_sigma_C * z[i];
  std::string truth;
  for (const auto& [name, value] : options.true_params) truth += fmt::format("{}{}={:g}", truth.empty() ? "" : ", ", name, value);
  out.run.source = fmt::format("synthetic run ({}{}noise {:g} K, seed {})", inputs.source.empty() ? "" : inputs.source + "; ",
                               truth.empty() ? "" : truth + "; ", options.noise_sigma_C, options.seed);
  validate_bench_run(out.run, out.run.source);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return out;
}

SyntheticRun synthesize_run(const gearbox::GearboxSpec& spec, const ProgrammeOptions& programme, const SyntheticRunOptions& options) {
  BenchRun in = bench_programme(programme);
  in.source = fmt::format("programme x{:g} torque, x{:g} speed, ambient {:g} degC", programme.torque_scale, programme.speed_scale,
                          programme.ambient_C);
  return synthesize_run(spec, in, options);
}

}  // namespace edrive::thermal
