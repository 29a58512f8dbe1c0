// `edrive diagnose` on a steady-state map: builds the statistics engine's input from the gearbox bench. At every
// measured point the converged steady state gives the nominal model loss and, by the implicit-function theorem
// (one extra solve with the factorised exact Jacobian per effect), the effect signatures d(loss)/d(beta) at
// beta = 0. The nonlinear refit re-solves the bench with the selected betas.
#pragma once

#include <string>
#include <vector>

#include "models/analysis/operating_point.h"
#include "models/diagnose/effect_selection.h"
#include "models/gearbox/gearbox_bench.h"

namespace edrive::diagnose {

// Signatures d(loss_W)/d(beta) at the bench's current parameters, one column per effect id, one row per point.
Eigen::MatrixXd effect_signatures(gearbox::GearboxBench& bench, const std::vector<analysis::OperatingPoint>& ops,
                                  const std::vector<std::string>& ids, std::vector<double>* model_W = nullptr);

struct MapDiagnosisInput {
  Input input;
  std::vector<std::string> ids;  // effect ids in the column order of the signatures
};

// Assembles the engine input for a measured map (sigma from the points, or from the noise model of the measured map).
MapDiagnosisInput map_diagnosis_input(gearbox::GearboxBench& bench, const LubricantSpec& oil, const analysis::MeasuredMap& m,
                                      const Options& options, bool nonlinear_refit = true);

// Sets all effect parameters of the given ids to the betas (others unchanged).
void set_effects(gearbox::GearboxBench& bench, const std::vector<std::string>& ids, const std::vector<double>& betas);

}  // namespace edrive::diagnose
