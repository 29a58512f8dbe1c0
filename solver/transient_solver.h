// Transient solver: SUNDIALS IDAS with the KLU sparse direct solver and the model's exact Jacobian.
// Consistent initialisation (IDASetId + IDACalcIC), root finding for mode events with re-initialisation,
// a chattering guard, output at requested times into a Result.
// Optional forward parameter sensitivities s_j = dy/dp_j (IDAS, exact sensitivity residual), see
// enable_sensitivities().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lib/model.h"
#include "lib/result.h"
#include "solver/sensitivity_result.h"

namespace edrive {

struct TransientOptions {
  double rtol = 1e-6;
  // Absolute tolerance per unit of a variable's nominal scale: atol_i = atol * nominal_i.
  double atol = 1e-8;
  // Absolute tolerances set per unknown (full name -> tolerance in the unknown's own unit), overriding
  // atol * nominal: for states whose small-scale motion does not matter to the results (e.g. the twist of a
  // lightly damped shaft). An unknown name the model does not have is an error.
  std::map<std::string, double> absolute_tolerances;
  // Absolute tolerances per unit (unit string as the unknowns declare it, e.g. "W" -> tolerance in W) for every
  // unknown of that unit that absolute_tolerances does not name: a policy for a whole model (e.g. "every power to
  // 0.1 W"). A unit no unknown has is ignored, so one policy serves variants of a model.
  std::map<std::string, double> unit_absolute_tolerances;
  double max_step = 0.0;          // 0: no limit
  // Highest BDF order IDAS may use (1..5; IDASetMaxOrd). 0: IDAS's default 5.
  int max_order = 0;
  // Leave the algebraic unknowns out of IDAS's local error test (IDASetSuppressAlg). Sound for index-1 DAEs
  // (the algebraic unknowns follow the differential ones); it lets a run start from an exact rest state whose
  // algebraic unknowns then grow from zero (e.g. torques behind ramped inputs), where the error test at
  // t0 would otherwise fail at h ~ 1e-9 on their inconsistent start derivatives.
  bool suppress_algebraic_error_test = false;
  long max_steps = 500000;        // per output interval
  bool compute_initial_conditions = true;
  // Chattering guard: more than this many events within `chatter_window_s` is an error.
  int chatter_max_events = 50;
  double chatter_window_s = 1e-6;
  int max_events = 100000;
  // Event iteration: at most this many re-initialisations at one instant while modes keep changing (Modelica's
  // event iteration: after every event the solver re-checks every component's modes until none changes).
  int max_event_iterations = 20;
  // Recovery from a corrector failure (IDA_CONV_FAIL: Newton's iteration fails at every step size down to
  // IDAS's minimum): restart from the last accepted step with the algebraic unknowns and all derivatives made
  // consistent again (IDAReInit + IDACalcIC, as after an event), at most this many times per run; each restart
  // is counted in Result::stats.corrector_restarts and listed in Result::events. A second failure at the same
  // time is an error. 0: a corrector failure is an error (default). For models with switching laws whose
  // corners Newton's iterates can straddle while the accepted algebraic part drifts off its equations
  // (the vehicle's driver/VCU/brake chain, docs/vehicle.md "Solver settings").
  int max_corrector_restarts = 0;
};

// Forward sensitivities (opt-in, TransientSolver::enable_sensitivities).
struct SensitivityOptions {
  // Include the sensitivities in IDAS's local error test (IDASetSensErrCon). Their tolerances are IDAS's
  // estimated ones (IDASensEEtolerances): rtol as for y and, per unknown, atol_i / pbar_j with pbar_j = |p_j|
  // (1 if p_j = 0), i.e. the scaled sensitivity p_j dy/dp_j gets the absolute tolerance of y.
  // Off: only the state controls the step size (cheaper, the sensitivities are less accurate).
  bool error_control = true;
  // IDA_STAGGERED (the sensitivity systems are solved after the state has converged in each step, with the
  // same Jacobian) or IDA_SIMULTANEOUS. Staggered is the robust choice: near an exactly stationary state the
  // simultaneous corrector was seen to lose accuracy (1e-2 relative on the heated-capacity test at equilibrium).
  // Known IDAS limitation in both: when the state is exactly stationary (e.g. started at its equilibrium) while
  // the sensitivities still evolve, IDAS's order selection (driven by the state) stays at order 1 and the
  // sensitivity error test then forces very small steps (1.5e5 steps instead of ~200 on that test).
  bool staggered = true;
  // s_j(t0) = dy0/dp_j per enabled parameter, each of size model.size(), in the order of the parameters given
  // to enable_sensitivities(). Empty: all zero (no start value depends on a parameter). The differential
  // components are kept; the algebraic ones (and s_j') are made consistent by IDACalcIC.
  std::vector<std::vector<double>> initial;
};

class TransientSolver {
 public:
  explicit TransientSolver(Model& model, TransientOptions options = {});
  ~TransientSolver();
  TransientSolver(const TransientSolver&) = delete;
  TransientSolver& operator=(const TransientSolver&) = delete;

  // Integrates from t0 and records at each of `output_times` (strictly increasing, > t0; t0 is recorded too).
  // Differential start values are fixed, algebraic ones are guesses corrected by IDACalcIC.
  Result simulate(double t0, const std::vector<double>& output_times);
  Result simulate(double t0, const std::vector<double>& output_times, std::vector<double> y0,
                  std::vector<double> yp0);

  // Forward parameter sensitivities. After this call every simulate() also integrates s_j = dy/dp_j for the
  // given parameters (global indices into model.parameters(), or full names) and records them at the output
  // times: sensitivities(). The sensitivity residual is exact, F_y s_j + F_y' s_j' + dF/dp_j, from the
  // model's dual-number Jacobian and parameter derivative; the model reads p from its ParameterSet.
  // Consistent initial sensitivities come from IDACalcIC (when compute_initial_conditions is on, otherwise
  // `initial` and s_j'(t0) = 0 must be consistent). At a mode event the sensitivities are re-initialised
  // with the state: continuous s_j, consistent algebraic part. The jumps of s_j caused by the dependence of
  // the event times on p are NOT included, so sensitivities after an event whose time depends on p_j are
  // those of the trajectory with the event time held fixed.
  // Throws ModelError naming the parameter (invalid index, unknown or repeated name) or a wrong `initial`.
  void enable_sensitivities(std::vector<int> param_indices, SensitivityOptions options = {});
  void enable_sensitivities(const std::vector<std::string>& param_names, SensitivityOptions options = {});
  void disable_sensitivities();
  bool sensitivities_enabled() const { return !sens_params_.empty(); }
  // Sensitivities of the last run (empty if none were enabled).
  const SensitivityResult& sensitivities() const { return sens_result_; }

  // Initial values after IDACalcIC of the last run.
  const std::vector<double>& consistent_y0() const { return y0_consistent_; }
  const std::vector<double>& consistent_yp0() const { return yp0_consistent_; }
  // The modes the last run ended in (every run starts from the declared initial modes, in a fresh workspace).
  const std::vector<int>& final_modes() const { return final_modes_; }

  // Output grid t0 + k * interval up to stop (inclusive).
  static std::vector<double> grid(double t0, double stop, double interval);

 private:
  Model& model_;
  TransientOptions options_;
  std::vector<double> y0_consistent_, yp0_consistent_;
  std::vector<int> final_modes_;
  std::vector<int> sens_params_;
  SensitivityOptions sens_options_;
  SensitivityResult sens_result_;
};

}  // namespace edrive
