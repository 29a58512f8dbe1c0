// Bootstrap inclusion probabilities (diagnosis.md step 4): the points are resampled with replacement
// (o.bootstrap times, seeded stream 2) and the whole selection, gates included, is rerun on the model
// linearised at the final betas, f(beta) ~ f(b) + J (beta - b), i.e. on the residual of its beta = 0 point
// z_b = (y - f(b)) / sigma + A_sel b. In the linear path that is the nominal problem itself.
#pragma once

#include <vector>

#include "models/diagnose/linearisation.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

struct BootstrapInclusion {
  std::vector<double> per_effect;                // share of resamples selecting each effect (NaN without bootstrap)
  std::vector<std::vector<int>> selected_sets;   // the selected set of every resample

  // Share of resamples that select any of `members` (NaN without bootstrap): twins split their votes, the
  // group is selected every time.
  double of_any(const std::vector<int>& members) const;
};

BootstrapInclusion bootstrap_inclusion(const SelectionContext& ctx, const Linearisation& fin);

}  // namespace edrive::diagnose
