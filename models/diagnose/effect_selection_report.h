// The last stage of the diagnosis: the parts the stages returned, assembled into the report with what only the
// whole can say (the ranked effects with their refit betas, inclusion and stand-ins; the next measurements;
// the warnings in stage order).
#pragma once

#include <vector>

#include "models/diagnose/bootstrap_inclusion.h"
#include "models/diagnose/data_summary.h"
#include "models/diagnose/effect_selection.h"
#include "models/diagnose/selection_confounding.h"
#include "models/diagnose/selection_context.h"
#include "models/diagnose/selection_refit.h"
#include "models/diagnose/selection_steps.h"
#include "models/diagnose/where_it_fails.h"

namespace edrive::diagnose {

struct DiagnosisParts {
  DataSummary data;
  WhereItFails where;
  std::vector<EffectScreen> screening;
  SelectionOutcome selection;
  RefitOutcome refit;
  BootstrapInclusion inclusion;
  ConfoundingOutcome confounding;
  Unexplained unexplained;
};

Report assemble_report(const SelectionContext& ctx, DiagnosisParts parts);

}  // namespace edrive::diagnose
