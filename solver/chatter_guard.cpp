#include "solver/chatter_guard.h"

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive {

void ChatterGuard::count_mode_change(double t, const std::string& root) {
  recent_.push_back(t);
  while (!recent_.empty() && recent_.front() < t - window_s_) recent_.pop_front();
  if (static_cast<int>(recent_.size()) > max_events_) {
    throw SolverError(fmt::format("chattering: {} mode changes within {} s at t = {:.9g} s ({}); add hysteresis "
                                  "or check the switching condition",
                                  recent_.size(), window_s_, t, root));
  }
}

}  // namespace edrive
