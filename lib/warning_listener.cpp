#include "lib/warning_listener.h"

namespace edrive {

namespace {
// Per thread: evaluations on other threads (another run's trial states) are not heard.
thread_local const WarningListener* current_listener = nullptr;
}  // namespace

WarningListener::WarningListener(const Model& model, WarningLog& log)
    : model_(&model), log_(&log), was_listening_(log.listening()), outer_(current_listener) {
  log_->listen(true);
  current_listener = this;
}

WarningListener::~WarningListener() {
  log_->listen(was_listening_);
  current_listener = outer_;
}

WarningLog* WarningListener::log_for(const Model& model) {
  // The innermost listener to this model (an occasion of one model may evaluate inside another's).
  for (const WarningListener* l = current_listener; l != nullptr; l = l->outer_)
    if (l->model_ == &model) return l->log_;
  return nullptr;
}

}  // namespace edrive
