// The per-run state of evaluating an assembled model (Drake's Context): the components' modes, the scratch
// buffers of the evaluation and the warning log. The assembled Model is read-only; everything a run changes
// lives here and is passed to every evaluation (Model::residual(ws, ...)), so two runs of one model never
// share state. Made by Model::make_workspace(), the one place the modes take their declared initial values.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "lib/warning_log.h"

namespace edrive {

class Model;

class Workspace {
 public:
  // Every component's modes, at ComponentLayout::mode_base; a transient solver switches them at events.
  std::vector<int>& modes() { return modes_; }
  const std::vector<int>& modes() const { return modes_; }
  // What the components reported at the occasions counted with this workspace (Model::count_warning_occasion).
  WarningLog& warning_log() { return warnings_; }
  const WarningLog& warning_log() const { return warnings_; }
  // The model this workspace belongs to (its buffers are sized for that model only).
  const Model& model() const { return *model_; }

 private:
  friend class Model;
  Workspace(const Model& model, std::vector<int> modes, std::size_t local_rows, std::size_t scratch, std::size_t unknowns,
            std::size_t equations);

  const Model* model_;
  std::vector<int> modes_;
  std::vector<double> local_r_;   // every component's local residual rows, before the row sums (Model::residual)
  std::vector<double> scratch_;   // one component's gathered slots and its local residual or Jacobian block
  std::vector<double> zero_yp_;   // y' = 0, for evaluations at a steady state (y' given as nullptr)
  std::vector<double> occasion_F_;  // the residual count_warning_occasion evaluates (the reports are what it wants)
  WarningLog warnings_;
};

inline Workspace::Workspace(const Model& model, std::vector<int> modes, std::size_t local_rows, std::size_t scratch,
                            std::size_t unknowns, std::size_t equations)
    : model_(&model),
      modes_(std::move(modes)),
      local_r_(local_rows, 0.0),
      scratch_(scratch, 0.0),
      zero_yp_(unknowns, 0.0),
      occasion_F_(equations, 0.0) {}

}  // namespace edrive
