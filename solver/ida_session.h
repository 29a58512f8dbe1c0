// One transient run on IDAS (internal to solver/; TransientSolver::simulate drives it). The session owns IDAS's
// memory, the vectors, the KLU linear solver and the forward-sensitivity state of the run, and the Result it
// records, and the run's Workspace (lib/workspace.h): made fresh for the run, so the modes start at their declared
// initial values and switch in it as the run goes; the model itself is not changed.
//
// The run, as simulate() reads it: start() makes the initial values and modes consistent; step_to(t_out)
// integrates toward the next output time and says what stopped it; on_root() handles a located zero crossing
// (mode switch, event iteration, restart), on_conv_fail() restarts from the last accepted step after a
// corrector failure, on_first_step_error_fail() retries a (re)start's first step without the algebraic
// unknowns in the error test; record_output() stores the state at each output time; finish() hands the Result on.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lib/model.h"
#include "lib/result.h"
#include "solver/chatter_guard.h"
#include "solver/ida_callbacks.h"
#include "solver/sensitivity_residual_cache.h"
#include "solver/sensitivity_result.h"
#include "solver/sundials_handles.h"
#include "solver/transient_solver.h"

namespace edrive {

// What ended one call of IdaSession::step_to().
enum class IdaStep {
  reached_output,               // at t_out: record it
  root,                         // a zero crossing located before t_out: on_root()
  corrector_failure,            // IDA_CONV_FAIL with restarts left: on_conv_fail()
  error_test_failure_at_start,  // IDA_ERR_FAIL on a (re)start's first step: on_first_step_error_fail()
};

class IdaSession {
 public:
  // IDAS set up at t0 from y0, y'0 (size model.size()) with the options' tolerances, the KLU linear solver on
  // the model's Jacobian pattern and its zero crossings. Throws ModelError for a wrong tolerance option.
  IdaSession(const Model& model, const TransientOptions& options, double t0, const std::vector<double>& y0,
             const std::vector<double>& yp0);
  IdaSession(const IdaSession&) = delete;
  IdaSession& operator=(const IdaSession&) = delete;

  // Adds forward sensitivities for the parameters `params` (global indices), recorded into `out` (before start()).
  void enable_sensitivities(const std::vector<int>& params, const SensitivityOptions& options, SensitivityResult& out);

  // Consistent initial values (IDACalcIC towards the first output time) and modes (initial event iteration);
  // records t0 as the first sample.
  void start(const std::vector<double>& output_times);
  // Integrates towards t_out. Throws SolverError for a failure it cannot recover from.
  IdaStep step_to(double t_out);
  // A located zero crossing: modes switched by the crossing directions, then the event iteration.
  void on_root(double t_out);
  // A corrector failure: restart from the last accepted step with consistent algebraic unknowns.
  void on_conv_fail(double t_out);
  // The error test failed on the first step of a (re)start: retry with the algebraic unknowns out of it.
  void on_first_step_error_fail();
  // The state (and sensitivities) at the output time t_out, reached by step_to().
  void record_output(double t_out);
  // Adds the last counters and the run's warnings to the Result and returns it; the session is done.
  Result finish();
  // The run's state: its modes (as the run left them at the end) and warning log.
  const Workspace& workspace() const { return workspace_; }

  std::vector<double> y() const;
  std::vector<double> yp() const;

 private:
  // What a (re)initialisation is for: named in its errors; a corrector restart needs consistent values even
  // with compute_initial_conditions off.
  enum class Occasion { start, initial_event_iteration, mode_event, corrector_restart, corrector_event_iteration };
  static const char* describe(Occasion occasion);

  void create_vectors(const std::vector<double>& y0, const std::vector<double>& yp0);
  void create_ida(double t0);
  void attach_klu_and_roots();
  void create_sensitivity_vectors(const SensitivityOptions& options);
  void init_idas_sensitivities(const std::vector<int>& params, const SensitivityOptions& options);
  void check_sensitivity_call(int flag, const char* what) const;

  void calc_ic(double t_out, Occasion occasion);
  void restart_ida();
  void reinitialise(double t_out, Occasion occasion);
  void recheck_modes(double t_out, EventRecord& ev, Occasion occasion);
  void iterate_modes(double t_out, std::vector<int> before, std::vector<const Component*> changed, const int* direction,
                     EventRecord& ev, Occasion occasion);
  std::string located_roots() const;
  void load_last_accepted_step(double t_n);
  void load_sensitivities_at_event();
  void relax_algebraic_error_test(bool relax);
  void append_sensitivities(double t);
  void accumulate_stats();

  const Model& model_;
  const TransientOptions& options_;
  const int n_;
  Workspace workspace_;
  IdaCallbackData callbacks_;
  Result result_;
  ChatterGuard chatter_;

  double t_ = 0.0;                          // IDAS's time: the last step, restart or output reached
  double last_start_t_ = 0.0;               // time of the last (re)start of IDAS
  double last_restart_t_ = -INFINITY;       // time of the last corrector restart
  bool algebraic_test_relaxed_ = false;     // see on_first_step_error_fail()
  std::vector<int> roots_;                  // IDAGetRootInfo: the directions of the located crossings

  // Forward sensitivities (none: ns_ = 0).
  int ns_ = 0;
  int ism_ = 0;                             // IDA_STAGGERED or IDA_SIMULTANEOUS
  SensitivityResidualCache sens_cache_;
  SensitivityResult* sens_out_ = nullptr;

  // Freed in reverse order: IDAS's memory first, the context last.
  SundialsContext ctx_;
  OwnedVector y_, yp_, id_, atol_;
  OwnedMatrix jacobian_;
  OwnedLinearSolver klu_;
  OwnedVectorArray yS_, ypS_;
  IdaMemory ida_;
};

}  // namespace edrive
