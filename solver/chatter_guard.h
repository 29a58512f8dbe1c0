// Chattering guard of a transient run: more than `max_events` mode changes within `window_s` means the model
// switches without progress (TransientOptions::chatter_max_events, chatter_window_s).
#pragma once

#include <deque>
#include <string>

namespace edrive {

class ChatterGuard {
 public:
  ChatterGuard(int max_events, double window_s) : max_events_(max_events), window_s_(window_s) {}

  // Counts a mode change at t caused by `root`; throws SolverError naming the root and time when the window
  // holds too many.
  void count_mode_change(double t, const std::string& root);

 private:
  int max_events_;
  double window_s_;
  std::deque<double> recent_;  // times of the mode changes in the window ending at the last one
};

}  // namespace edrive
