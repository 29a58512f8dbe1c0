// Who hears Component::warn. While a WarningListener lives, the components of its model that are evaluated on
// this thread report into its log; without one they report nowhere. Model::count_warning_occasion opens one
// around the evaluation at an occasion's state, so the solver's trial states, evaluated with no listener, cost
// nothing and count nowhere. The assembled model itself holds no log: the log is the workspace's (lib/workspace.h).
#pragma once

#include "lib/warning_log.h"

namespace edrive {

class Model;

class WarningListener {
 public:
  // Listens to `model` into `log` on this thread until destroyed (an outer listener is restored then).
  WarningListener(const Model& model, WarningLog& log);
  ~WarningListener();
  WarningListener(const WarningListener&) = delete;
  WarningListener& operator=(const WarningListener&) = delete;

  // The log listening to `model` on this thread, or nullptr.
  static WarningLog* log_for(const Model& model);

 private:
  const Model* model_;
  WarningLog* log_;
  bool was_listening_;
  const WarningListener* outer_;
};

}  // namespace edrive
