// The stick/slip mode machine of the friction base (components/rotary/partial_friction.h, which Clutch, Brake and
// BearingFriction derive from): an event-driven equivalent of the mode logic of
// Modelica.Mechanics.Rotational.Interfaces.PartialFriction (Otter, Elmqvist, Mattsson 1999, "Hybrid modeling
// in Modelica based on the synchronous data flow principle").
// Unlike the smooth loss components (tanh(w / w_eps) regularisation), these elements switch exactly: they
// reproduce Modelica's stick/slip semantics (validated in docs/validation.md).
//
// Modes (Modelica's integer `mode`):
//   Forward  +1  sliding with w_rel > 0, friction torque tau = +tau_slide(w_rel)
//   Stuck     0  w_rel held at zero (written at acceleration level by the component), tau = holding torque
//   Backward -1  sliding with w_rel < 0, tau = -tau_slide(-w_rel)
//   Free      2  no normal force (fn <= 0): tau = 0
//
// Transitions (what Modelica's event iteration converges to):
//   any      -> Free      when the normal force is zero (free = fn <= 0)
//   Free     -> Forward / Backward / Stuck by the sign of w_rel when the normal force returns
//   Forward  -> Stuck     when w_rel falls through zero; Backward -> Stuck when it rises through zero
//   Stuck    -> Forward   when the holding torque exceeds the break-away torque tau0_max = peak * tau0
//                         (Modelica's startForward); Stuck -> Backward when it is below -tau0_max
// Modelica passes through "Stuck with startForward" until w_rel > 0 and keeps startForward while the path
// parameter exceeds tau0 (pre(startForward) and sa > tau0). Here the break-away goes straight to Forward with
// the sliding torque tau_slide(w_rel): w_rel is zero to within the lock drift (~1e-12 rad/s) at that instant,
// so the two differ only during that phase (~1e-10 s in the MSL reference results). At a located crossing of
// the stuck root the state may sit exactly on the threshold (|tau| = tau0_max to the last bit, where
// Modelica's strict sa > tau0_max would keep it stuck): there the machine breaks away on equality.
// A lock that cannot hold (|holding torque| > tau0_max right after the lock) slides through at the same
// instant: Forward -> Stuck -> Backward (event iteration, below).
//
// Root functions (one set per component, depending on the mode so that the threshold just crossed is never
// the one watched next, and none sits at zero after its own switch):
//   g0  Forward/Backward: w_rel;  Stuck: tau0_max - |tau|;  Free: 1 (nothing to watch)
//   g1  the normal force fn (falls to zero: Free; rises from zero: engage)
//
// Event iteration (Modelica's semantics). A condition can become true by a jump at another component's event
// (a step of the normal force, the holding torque of a stuck clutch when its neighbour locks); no root
// function shows a sign change for it. After every event and re-initialisation the transient solver calls
// recheck() on every component with modes (Component::recheck_modes) and re-initialises again until no mode
// changes, so such a switch happens at the same instant, as in Modelica's event iteration.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lib/grid_table.h"

namespace edrive {

enum class FrictionMode : int { Backward = -1, Stuck = 0, Forward = 1, Free = 2 };

// What the mode machine needs from the component at a root evaluation or an event (double values).
struct FrictionState {
  double w_rel = 0.0;     // relative speed of the frictional surfaces [rad/s]
  double tau = 0.0;       // friction torque unknown [N m]; the holding torque when stuck
  double tau0_max = 0.0;  // break-away torque peak * tau0 [N m]
  double fn = 1.0;        // normal force [N] (BearingFriction: 1, never free)
};

// A friction characteristic y(w) for w >= 0 given as rows (w, y) (Modelica's mu_pos / tau_pos tables):
// linear interpolation, linear extrapolation through the last two points at either end (Modelica's
// LinearSegments + LastTwoPoints). A single row is a constant characteristic.
inline Table1D friction_table(const std::string& name, const std::vector<std::pair<double, double>>& rows) {
  if (rows.empty()) throw InputError(fmt::format("table '{}' has no rows", name));
  std::vector<double> w, y;
  for (const auto& [wi, yi] : rows) {
    w.push_back(wi);
    y.push_back(yi);
  }
  if (rows.size() == 1) {  // constant: a two-point table with equal values
    w.push_back(w.front() + 1.0);
    y.push_back(y.front());
  }
  return Table1D(name, {w}, y, Interpolation::Linear, Extrapolation::Linear);
}

class FrictionModeMachine {
 public:
  static constexpr int kRoots = 2;

  static bool is_free(const FrictionState& s) { return !(s.fn > 0.0); }

  // The mode the machine moves to from `mode` in state s. w_rel_direction: +1 / -1 if the w_rel root (g0 in
  // a sliding mode) was found rising / falling, 0 otherwise; stuck_root_crossed: g0 of the stuck mode (the
  // holding torque reaching the break-away torque) was found; fn_direction: +1 / -1 if the normal-force root
  // g1 was found rising / falling at this instant. A located crossing decides its condition (Modelica: the
  // relation that fired takes its new value at the event), whatever the sign of fn in the last bits there:
  // the state at the returned root time can sit on either side of zero to within rounding.
  static int next(int mode, const FrictionState& s, int w_rel_direction, bool stuck_root_crossed = false,
                  int fn_direction = 0) {
    constexpr int kB = static_cast<int>(FrictionMode::Backward), kS = static_cast<int>(FrictionMode::Stuck),
                  kF = static_cast<int>(FrictionMode::Forward), kFree = static_cast<int>(FrictionMode::Free);
    const bool free = fn_direction < 0 || (fn_direction == 0 && is_free(s));
    if (free) return kFree;
    switch (mode) {
      case kF:
        return w_rel_direction < 0 ? kS : kF;
      case kB:
        return w_rel_direction > 0 ? kS : kB;
      case kS:
        // At the located crossing of |tau| through tau0_max (stuck_root_crossed) the state may sit exactly on
        // the threshold: break away there too.
        if (s.tau > s.tau0_max || (stuck_root_crossed && s.tau >= s.tau0_max)) return kF;
        if (s.tau < -s.tau0_max || (stuck_root_crossed && s.tau <= -s.tau0_max)) return kB;
        return kS;
      default:  // Free, normal force back: Modelica's pre(mode) == Free branch
        return s.w_rel > 0.0 ? kF : (s.w_rel < 0.0 ? kB : kS);
    }
  }

  static void roots(int mode, const FrictionState& s, double* g) {
    switch (static_cast<FrictionMode>(mode)) {
      case FrictionMode::Forward:
      case FrictionMode::Backward:
        g[0] = s.w_rel;
        break;
      case FrictionMode::Stuck:
        g[0] = s.tau0_max - std::abs(s.tau);
        break;
      default:
        g[0] = 1.0;
        break;
    }
    g[1] = s.fn;
  }

  // Mode update at located roots (direction per root of this component). Returns true if the mode changed.
  static bool update(int& mode, const FrictionState& s, const int* direction) {
    const bool sliding = mode == static_cast<int>(FrictionMode::Forward) || mode == static_cast<int>(FrictionMode::Backward);
    const bool stuck = mode == static_cast<int>(FrictionMode::Stuck);
    const int next_mode = next(mode, s, sliding ? direction[0] : 0, stuck && direction[0] != 0, direction[1]);
    if (next_mode == mode) return false;
    mode = next_mode;
    return true;
  }

  // Event iteration: the mode consistent with the re-initialised state s (a lock that cannot hold breaks away,
  // a normal force that jumped to zero or back frees or engages). `direction`: this component's roots located
  // at this instant (zeros if none); a normal-force crossing among them keeps deciding free/engaged. Returns
  // true if the mode changed.
  static bool recheck(int& mode, const FrictionState& s, const int* direction) {
    const int next_mode = next(mode, s, 0, false, direction[1]);
    if (next_mode == mode) return false;
    mode = next_mode;
    return true;
  }
};

}  // namespace edrive
