// Stage 5 of the diagnosis (diagnosis.md step 5): the confounded groups on the final linearisation (the
// nominal signatures in the linear path), each member with the beta it would take in place of the others, the
// measurements that separate them and the group's bootstrap inclusion; unselected effects in the span of the
// selected ones; and the collinearity index of the selected set. The pair and group algebra is confounding.h.
#pragma once

#include <string>
#include <vector>

#include "models/diagnose/bootstrap_inclusion.h"
#include "models/diagnose/linearisation.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

struct ConfoundingOutcome {
  std::vector<ConfoundGroup> groups;  // groups with a selected member first, then by |cos|
  double collinearity_index = 1.0;
  std::string collinearity_verdict;   // "ok", "warning" (> 10), "not identifiable" (> 20)
  std::vector<std::string> warnings;  // span of the selected set, collinearity
};

ConfoundingOutcome find_confounding(const SelectionContext& ctx, const Linearisation& fin, const BootstrapInclusion& inclusion);

}  // namespace edrive::diagnose
