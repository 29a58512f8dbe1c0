// diagnose(): the stages of docs/diagnosis.md in order, each reading the shared context and returning its
// part of the report.
#include "models/diagnose/effect_selection.h"

#include "models/diagnose/bootstrap_inclusion.h"
#include "models/diagnose/data_summary.h"
#include "models/diagnose/diagnosis_input_check.h"
#include "models/diagnose/effect_selection_report.h"
#include "models/diagnose/refit_model.h"
#include "models/diagnose/selection_confounding.h"
#include "models/diagnose/selection_context.h"
#include "models/diagnose/selection_refit.h"
#include "models/diagnose/selection_screen.h"
#include "models/diagnose/selection_steps.h"
#include "models/diagnose/unexplained_residual.h"
#include "models/diagnose/where_it_fails.h"

namespace edrive::diagnose {

Report diagnose(const Input& in) {
  validate_diagnosis_input(in);
  const SelectionContext ctx(in);
  const RefitModel model(ctx);
  DiagnosisParts parts;
  parts.data = summarise_data(ctx);                          // step 1: the data and noise
  parts.where = where_it_fails(ctx);                         // step 1: where the nominal model fails
  parts.screening = screen_effects(ctx);                     // step 2: one effect at a time
  parts.selection = select_effects(ctx, model);              // step 3: forward selection, out of sample
  parts.refit = refit_selected(ctx, model, parts.selection);  // step 4: bounded refit, intervals
  const Linearisation& fin = parts.selection.final_state();
  parts.inclusion = bootstrap_inclusion(ctx, fin);                        // step 4: inclusion probabilities
  parts.confounding = find_confounding(ctx, fin, parts.inclusion);        // step 5
  parts.unexplained = find_unexplained(ctx, parts.selection, parts.refit);  // step 6
  return assemble_report(ctx, std::move(parts));                          // step 7 and the report
}

}  // namespace edrive::diagnose
