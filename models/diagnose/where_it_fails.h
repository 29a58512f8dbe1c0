// Stage 1 of the diagnosis (diagnosis.md step 1): where the nominal model fails. Deviation and weighted
// residual per point, the fit quality, Spearman rank correlations of z with the operating conditions, the
// spin/load split, and the region where the residual concentrates.
#pragma once

#include <vector>

#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

struct WhereItFails {
  std::vector<double> dP_pct, z;  // per point: (1 - P_model / P_meas) 100, (P_meas - P_model) / sigma
  FitQuality before;
  std::vector<RankCorrelation> correlations;  // viscosity and acquisition order only where every point has one
  SpinLoadSplit spin_load;
  Region region;
};

WhereItFails where_it_fails(const SelectionContext& ctx);

}  // namespace edrive::diagnose
