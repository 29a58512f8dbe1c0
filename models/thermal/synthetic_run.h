// A synthetic measured bench run (issue 6 item 3): the gearbox with its thermal network is simulated on a
// programme with known ("true") parameters, and seeded Gaussian noise is added to the simulated oil temperature,
// which becomes the run's measured oil_temp_C. Used by the identification tests and by users to plan an
// experiment (does a programme determine the coefficients? `edrive synthesize-run` + `edrive identify`).
//
// The run starts with every node at the ambient temperature at t0 (a box soaked at the bench's ambient). The
// noise is drawn by Box-Muller from std::mt19937_64 (fully specified by the standard), so a seed gives the
// same run on every platform.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_programme.h"
#include "models/thermal/bench_run.h"
#include "models/thermal/thermal_bench.h"

namespace edrive::thermal {

struct SyntheticRunOptions {
  // Parameter values of the "true" gearbox (full names or unique suffixes, see resolve_fit_parameter); the
  // others keep the data file's values.
  std::vector<std::pair<std::string, double>> true_params;
  double noise_sigma_C = 0.5;  // standard deviation of the added noise [K] (0: the exact simulation)
  unsigned seed = 1;
  ThermalBenchOptions bench{};
};

struct SyntheticRun {
  BenchRun run;                   // inputs + measured (noisy) oil_temp_C
  std::vector<double> exact_oil_C;  // the simulated oil temperature before the noise
  double wall_s = 0.0;
};

// From any inputs (time_s, torque, speed, optional ambient; an existing oil_temp_C is replaced).
SyntheticRun synthesize_run(const gearbox::GearboxSpec& spec, const BenchRun& inputs, const SyntheticRunOptions& options);
// From a variant of the bundled programme (bench_programme.h).
SyntheticRun synthesize_run(const gearbox::GearboxSpec& spec, const ProgrammeOptions& programme, const SyntheticRunOptions& options);

// Seeded standard-normal draws (Box-Muller on std::mt19937_64), the same on every platform.
std::vector<double> seeded_normal(std::size_t n, unsigned seed);

}  // namespace edrive::thermal
