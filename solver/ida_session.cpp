#include "solver/ida_session.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "lib/error.h"
#include "solver/absolute_tolerances.h"
#include "solver/ida_failure_report.h"
#include "solver/serial_vector_ops.h"

namespace edrive {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Switches of one instant that the event iteration undid (a lock released at once: Backward -> Stuck -> Backward)
// are no switch: the mode it settled at is the one it had. Right after a break-away at loose tolerances, noise
// of w_rel around zero can make IDAS locate such a lock. A slide-through (Forward -> Stuck -> Backward) stays.
void drop_round_trips(EventRecord& ev) {
  auto same = [](const ModeChange& a, const ModeChange& b) { return a.component == b.component && a.mode == b.mode; };
  std::vector<ModeChange> kept;
  for (const ModeChange& mc : ev.changes) {
    const auto first = std::find_if(ev.changes.begin(), ev.changes.end(), [&](const ModeChange& o) { return same(o, mc); });
    const auto last = std::find_if(ev.changes.rbegin(), ev.changes.rend(), [&](const ModeChange& o) { return same(o, mc); });
    if (first->from != last->to) kept.push_back(mc);
  }
  if (kept.size() == ev.changes.size()) return;
  ev.changes = std::move(kept);
  ev.components.clear();
  for (const ModeChange& mc : ev.changes) ev.components.push_back(mc.component);
}

SolverError unsettled_event_iteration(double t, int max_iterations, const std::vector<const Component*>& changed, const char* why) {
  std::vector<std::string> names;
  for (const Component* c : changed) names.push_back(c->name());
  return SolverError(fmt::format("event iteration at t = {:.9g} s did not settle after {} re-initialisations: {} "
                                 "still switch ({}); check the switching conditions",
                                 t, max_iterations, fmt::join(names, ", "), why));
}

}  // namespace

const char* IdaSession::describe(Occasion occasion) {
  switch (occasion) {
    case Occasion::start: return "at the start";
    case Occasion::initial_event_iteration: return "initial event iteration";
    case Occasion::mode_event: return "after a mode event";
    case Occasion::corrector_restart: return "restart after a corrector failure";
    case Occasion::corrector_event_iteration: return "event iteration after a corrector restart";
  }
  return "";
}

// ---- Setup ----

IdaSession::IdaSession(const Model& model, const TransientOptions& options, double t0, const std::vector<double>& y0,
                       const std::vector<double>& yp0)
    : model_(model),
      options_(options),
      n_(model.size()),
      workspace_(model.make_workspace()),
      result_(model),
      chatter_(options.chatter_max_events, options.chatter_window_s),
      t_(t0),
      last_start_t_(t0),
      roots_(at(std::max(model.num_zero_crossings(), 1))) {
  callbacks_.model = &model_;
  callbacks_.workspace = &workspace_;
  SUNContext ctx = nullptr;
  check_sundials(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  ctx_.reset(ctx);
  create_vectors(y0, yp0);
  create_ida(t0);
  attach_klu_and_roots();
}

void IdaSession::create_vectors(const std::vector<double>& y0, const std::vector<double>& yp0) {
  for (OwnedVector* v : {&y_, &yp_, &id_, &atol_}) v->reset(N_VNew_Serial(n_, ctx_.get()));
  // The library's serial kernels are built without optimisation (solver/serial_vector_ops.h); IDAS clones its
  // work vectors from y, so these four cover every vector of the run.
  for (N_Vector v : {y_.get(), yp_.get(), id_.get(), atol_.get()}) {
    if (v == nullptr) throw SolverError(fmt::format("cannot allocate the solver's vectors ({} unknowns)", n_));
    use_optimised_serial_ops(v);
  }
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y_.get()));
  std::copy(yp0.begin(), yp0.end(), N_VGetArrayPointer(yp_.get()));
  const auto ids = model_.differential_ids();
  std::copy(ids.begin(), ids.end(), N_VGetArrayPointer(id_.get()));
  const auto atol = absolute_tolerances(model_, options_);
  std::copy(atol.begin(), atol.end(), N_VGetArrayPointer(atol_.get()));
}

void IdaSession::create_ida(double t0) {
  ida_.reset(IDACreate(ctx_.get()));
  if (!ida_) throw SolverError("IDACreate failed");
  void* ida = ida_.get();
  check_sundials(IDASetErrHandlerFn(ida, ida_error_handler, &callbacks_), "IDASetErrHandlerFn");
  check_sundials(IDAInit(ida, ida_residual, t0, y_.get(), yp_.get()), "IDAInit");
  check_sundials(IDASetUserData(ida, &callbacks_), "IDASetUserData");
  check_sundials(IDASVtolerances(ida, options_.rtol, atol_.get()), "IDASVtolerances");
  check_sundials(IDASetId(ida, id_.get()), "IDASetId");
  check_sundials(IDASetMaxNumSteps(ida, options_.max_steps), "IDASetMaxNumSteps");
  if (options_.max_step > 0.0) check_sundials(IDASetMaxStep(ida, options_.max_step), "IDASetMaxStep");
  if (options_.max_order > 0) check_sundials(IDASetMaxOrd(ida, options_.max_order), "IDASetMaxOrd");
  if (options_.suppress_algebraic_error_test) check_sundials(IDASetSuppressAlg(ida, SUNTRUE), "IDASetSuppressAlg");
}

void IdaSession::attach_klu_and_roots() {
  const SparsePattern& pat = model_.jacobian_pattern();
  jacobian_.reset(SUNSparseMatrix(n_, n_, pat.nnz(), CSC_MAT, ctx_.get()));
  klu_.reset(SUNLinSol_KLU(y_.get(), jacobian_.get(), ctx_.get()));
  if (!jacobian_ || !klu_) throw SolverError("cannot create the KLU linear solver");
  check_sundials(IDASetLinearSolver(ida_.get(), klu_.get(), jacobian_.get()), "IDASetLinearSolver");
  check_sundials(IDASetJacFn(ida_.get(), ida_jacobian), "IDASetJacFn");
  const int nroots = model_.num_zero_crossings();
  if (nroots > 0) {
    check_sundials(IDARootInit(ida_.get(), nroots, ida_zero_crossings), "IDARootInit");
    check_sundials(IDASetNoInactiveRootWarn(ida_.get()), "IDASetNoInactiveRootWarn");
  }
}

// ---- Forward sensitivities (opt-in: nothing of this runs without enable_sensitivities()) ----

void IdaSession::enable_sensitivities(const std::vector<int>& params, const SensitivityOptions& options, SensitivityResult& out) {
  const ParameterSet& ps = model_.parameters();
  std::vector<std::string> pnames;
  for (int p : params) pnames.push_back(ps.info(p).name);
  std::vector<std::string> unames;
  for (const auto& u : model_.unknowns()) unames.push_back(u.name);
  out = SensitivityResult(std::move(unames), params, std::move(pnames));
  sens_out_ = &out;
  sens_cache_ = SensitivityResidualCache(model_, workspace_, params);
  callbacks_.sens = &sens_cache_;
  ns_ = static_cast<int>(params.size());
  ism_ = options.staggered ? IDA_STAGGERED : IDA_SIMULTANEOUS;
  create_sensitivity_vectors(options);
  init_idas_sensitivities(params, options);
}

void IdaSession::create_sensitivity_vectors(const SensitivityOptions& options) {
  yS_ = OwnedVectorArray(ns_, y_.get());
  ypS_ = OwnedVectorArray(ns_, y_.get());
  if (yS_.get() == nullptr || ypS_.get() == nullptr) throw SolverError("cannot allocate the sensitivity vectors");
  for (int j = 0; j < ns_; ++j) {
    double* s = N_VGetArrayPointer(yS_[j]);
    if (options.initial.empty()) std::fill(s, s + n_, 0.0);
    else std::copy(options.initial[at(j)].begin(), options.initial[at(j)].end(), s);
    N_VConst(0.0, ypS_[j]);
  }
}

void IdaSession::init_idas_sensitivities(const std::vector<int>& params, const SensitivityOptions& options) {
  // The user data of the sensitivity residual is the one set by IDASetUserData.
  check_sensitivity_call(IDASensInit(ida_.get(), ns_, ism_, ida_sensitivity_residual, yS_.get(), ypS_.get()), "IDASensInit");
  check_sensitivity_call(IDASensEEtolerances(ida_.get()), "IDASensEEtolerances");
  std::vector<double> pbar(at(ns_));
  for (int j = 0; j < ns_; ++j) {
    const double v = std::abs(model_.parameters().value(params[at(j)]));
    pbar[at(j)] = v > 0.0 && std::isfinite(v) ? v : 1.0;
  }
  // p = NULL: IDAS's parameter array is not used (exact sensitivity residual); pbar scales the tolerances only.
  check_sensitivity_call(IDASetSensParams(ida_.get(), nullptr, pbar.data(), nullptr), "IDASetSensParams");
  check_sensitivity_call(IDASetSensErrCon(ida_.get(), options.error_control ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
}

void IdaSession::check_sensitivity_call(int flag, const char* what) const {
  if (flag < 0)
    throw SolverError(fmt::format("{} failed for the sensitivities with respect to {}: {} (flag {}){}", what,
                                  fmt::join(sens_out_->parameter_names(), ", "), ida_flag_name(flag), flag,
                                  callbacks_.ida_message.empty() ? std::string() : " (" + callbacks_.ida_message + ")"));
}

// ---- The run ----

void IdaSession::start(const std::vector<double>& output_times) {
  const double t_first_output = output_times.empty() ? t_ + 1.0 : output_times.front();
  calc_ic(t_first_output, Occasion::start);
  // Modes consistent with the initial state (Modelica's initial event iteration).
  EventRecord ev;
  ev.time = t_;
  ev.root = "initial event iteration";
  recheck_modes(t_first_output, ev, Occasion::initial_event_iteration);
  if (!ev.components.empty()) result_.events.push_back(std::move(ev));
  result_.reserve(output_times.size() + 1);
  result_.append(workspace_, t_, N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(yp_.get()));
  if (ns_ > 0) append_sensitivities(t_);
}

IdaStep IdaSession::step_to(double t_out) {
  if (t_ >= t_out) return IdaStep::reached_output;
  if (t_out - t_ <= 16.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_) + std::abs(t_out))) {
    // An event or restart sits on the output time to within rounding: IDAS cannot start a step that short
    // ("tout too close to t0"); the state at t_out is the re-initialised state.
    t_ = t_out;
    return IdaStep::reached_output;
  }
  const int flag = IDASolve(ida_.get(), t_out, &t_, y_.get(), yp_.get(), IDA_NORMAL);
  callbacks_.rethrow_pending_error();
  if (flag == IDA_CONV_FAIL && result_.stats.corrector_restarts < options_.max_corrector_restarts) return IdaStep::corrector_failure;
  if (flag == IDA_ERR_FAIL && t_ == last_start_t_ && !options_.suppress_algebraic_error_test && !algebraic_test_relaxed_)
    return IdaStep::error_test_failure_at_start;
  if (flag < 0) throw SolverError(describe_step_failure(model_, ida_.get(), callbacks_, flag, t_out));
  // Past the first step of the (re)start: IDAS has a history, the error test includes the algebraic unknowns again.
  if (algebraic_test_relaxed_ && t_ > last_start_t_) relax_algebraic_error_test(false);
  return flag == IDA_ROOT_RETURN ? IdaStep::root : IdaStep::reached_output;
}

void IdaSession::on_root(double t_out) {
  check_sundials(IDAGetRootInfo(ida_.get(), roots_.data()), "IDAGetRootInfo");
  if (ns_ > 0) load_sensitivities_at_event();
  std::vector<int> before = workspace_.modes();
  auto changed = model_.update_modes(workspace_, t_, N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(yp_.get()), roots_.data());
  ++result_.stats.events;
  EventRecord ev;
  ev.time = t_;
  ev.root = located_roots();
  if (!changed.empty()) {
    chatter_.count_mode_change(t_, ev.root);
    iterate_modes(t_out, std::move(before), std::move(changed), roots_.data(), ev, Occasion::mode_event);
  } else {
    // No mode changed: restart IDAS anyway, so its root search begins afresh from this point. A root function
    // that stays exactly zero (a normal force held at zero) or a second root within the same step would
    // otherwise make IDAS's continuation check fail ("root found at and very near t").
    restart_ida();
  }
  result_.events.push_back(std::move(ev));
  if (result_.stats.events > options_.max_events)
    throw SolverError(fmt::format("more than {} events by t = {} s", options_.max_events, t_));
}

void IdaSession::on_conv_fail(double t_out) {
  double t_n = t_;
  check_sundials(IDAGetCurrentTime(ida_.get(), &t_n), "IDAGetCurrentTime");
  if (t_n <= last_restart_t_) {
    throw SolverError(describe_step_failure(model_, ida_.get(), callbacks_, IDA_CONV_FAIL, t_out) +
                      fmt::format("; a restart from t = {:.9g} s did not get past it", t_n));
  }
  last_restart_t_ = t_n;
  load_last_accepted_step(t_n);
  ++result_.stats.corrector_restarts;
  EventRecord ev;
  ev.time = t_n;
  ev.root = "corrector failure: restarted with consistent algebraic unknowns";
  t_ = t_n;
  reinitialise(t_out, Occasion::corrector_restart);
  // The consistent algebraic part may put a switching condition across its threshold.
  recheck_modes(t_out, ev, Occasion::corrector_event_iteration);
  result_.events.push_back(std::move(ev));
}

void IdaSession::on_first_step_error_fail() {
  // The error test failed on the first step of a (re)start, down to IDAS's minimum step. IDACalcIC leaves the
  // derivatives of algebraic unknowns at their guesses (0), so an algebraic unknown that moves from the start
  // (a sine output) fails the test at every step size. Restart with the algebraic unknowns out of the error
  // test (sound for index-1 DAEs: they follow the differential ones) until this output time; once IDAS has a
  // history the test includes them again (step_to).
  restart_ida();
  relax_algebraic_error_test(true);
  ++result_.stats.algebraic_test_relaxations;
}

void IdaSession::record_output(double t_out) {
  result_.append(workspace_, t_out, N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(yp_.get()));
  if (ns_ > 0) {
    double t_s = t_out;
    check_sundials(IDAGetSens(ida_.get(), &t_s, yS_.get()), "IDAGetSens");
    append_sensitivities(t_out);
  }
}

Result IdaSession::finish() {
  accumulate_stats();
  result_.warnings = workspace_.warning_log();
  if (ns_ > 0) {
    sens_out_->stats.residual_calls = sens_cache_.calls;
    sens_out_->stats.jacobian_evaluations = sens_cache_.evaluations;
  }
  return std::move(result_);
}

std::vector<double> IdaSession::y() const {
  const double* v = N_VGetArrayPointer(y_.get());
  return std::vector<double>(v, v + n_);
}

std::vector<double> IdaSession::yp() const {
  const double* v = N_VGetArrayPointer(yp_.get());
  return std::vector<double>(v, v + n_);
}

// ---- (Re)initialisation and the event iteration ----

void IdaSession::calc_ic(double t_out, Occasion occasion) {
  const bool always = occasion == Occasion::corrector_restart || occasion == Occasion::corrector_event_iteration;
  if (!options_.compute_initial_conditions && !always) return;
  const double tout1 = t_out > t_ ? t_out : t_ + 1e-3;
  const int flag = IDACalcIC(ida_.get(), IDA_YA_YDP_INIT, tout1);
  callbacks_.rethrow_pending_error();
  if (flag < 0) throw SolverError(describe_ic_failure(model_, callbacks_, flag, describe(occasion), t_, y_.get(), yp_.get()));
  check_sundials(IDAGetConsistentIC(ida_.get(), y_.get(), yp_.get()), "IDAGetConsistentIC");
  if (ns_ > 0) check_sundials(IDAGetSensConsistentIC(ida_.get(), yS_.get(), ypS_.get()), "IDAGetSensConsistentIC");
}

// IDAReInit at the current time and state. It resets IDAS's counters: they are added to the result first.
void IdaSession::restart_ida() {
  accumulate_stats();
  check_sundials(IDAReInit(ida_.get(), t_, y_.get(), yp_.get()), "IDAReInit");
  last_start_t_ = t_;
  if (ns_ > 0) {
    // Continuous s through the restart; IDACalcIC makes its algebraic part consistent. At an event the jump of s
    // from dt_event/dp is not included (see enable_sensitivities()).
    sens_cache_.invalidate();  // the Jacobian depends on the modes
    check_sundials(IDASensReInit(ida_.get(), ism_, yS_.get(), ypS_.get()), "IDASensReInit");
  }
}

void IdaSession::reinitialise(double t_out, Occasion occasion) {
  restart_ida();
  calc_ic(t_out, occasion);
}

// The event iteration with no root located: every component's modes re-checked at the current state.
void IdaSession::recheck_modes(double t_out, EventRecord& ev, Occasion occasion) {
  std::vector<int> before = workspace_.modes();
  auto changed = model_.recheck_modes(workspace_, t_, N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(yp_.get()), nullptr);
  iterate_modes(t_out, std::move(before), std::move(changed), nullptr, ev, occasion);
}

// Event iteration (Modelica's semantics): re-check every component's modes at the re-initialised state and
// re-initialise again until none changes. `changed` holds the switches already made (by the located roots),
// `before` the modes before those switches, `direction` the roots located at this instant (nullptr: none).
void IdaSession::iterate_modes(double t_out, std::vector<int> before, std::vector<const Component*> changed,
                               const int* direction, EventRecord& ev, Occasion occasion) {
  for (int pass = 0; !changed.empty(); ++pass) {
    if (pass >= options_.max_event_iterations) throw unsettled_event_iteration(t_, options_.max_event_iterations, changed, describe(occasion));
    for (const Component* c : changed) ev.components.push_back(c->name());
    for (auto& mc : model_.mode_changes_since(workspace_, before)) ev.changes.push_back(std::move(mc));
    reinitialise(t_out, occasion);
    ++result_.stats.reinitialisations;
    before = workspace_.modes();
    changed = model_.recheck_modes(workspace_, t_, N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(yp_.get()), direction);
  }
  drop_round_trips(ev);
}

std::string IdaSession::located_roots() const {
  std::string names;
  for (int k = 0; k < model_.num_zero_crossings(); ++k)
    if (roots_[at(k)] != 0) names += (names.empty() ? "" : ", ") + model_.zero_crossing_name(k);
  return names;
}

// y_n and y'_n at the last accepted step t_n from IDAS's history (its interpolant at t_n; the failed step's
// iterates are discarded).
void IdaSession::load_last_accepted_step(double t_n) {
  check_sundials(IDAGetDky(ida_.get(), t_n, 0, y_.get()), "IDAGetDky");
  // y'_n: the interpolant's slope; before the first step of a (re)start there is none (IDA_BAD_K) and
  // the last y' stays. IDACalcIC recomputes the differential derivatives anyway (it is a start guess).
  if (IDAGetDky(ida_.get(), t_n, 1, yp_.get()) < 0) {
    N_Vector yp_cur = nullptr;
    if (IDAGetCurrentYp(ida_.get(), &yp_cur) >= 0 && yp_cur != nullptr) N_VScale(1.0, yp_cur, yp_.get());
  }
  if (ns_ > 0) {
    check_sundials(IDAGetSensDky(ida_.get(), t_n, 0, yS_.get()), "IDAGetSensDky");
    if (IDAGetSensDky(ida_.get(), t_n, 1, ypS_.get()) < 0)
      for (int j = 0; j < ns_; ++j) N_VConst(0.0, ypS_[j]);  // a start guess, as above
  }
}

// s and s' at the event (before the modes change; they are the start values of the next segment).
void IdaSession::load_sensitivities_at_event() {
  double t_s = t_;
  check_sundials(IDAGetSens(ida_.get(), &t_s, yS_.get()), "IDAGetSens");
  check_sundials(IDAGetSensDky(ida_.get(), t_, 1, ypS_.get()), "IDAGetSensDky");
}

void IdaSession::relax_algebraic_error_test(bool relax) {
  check_sundials(IDASetSuppressAlg(ida_.get(), relax ? SUNTRUE : SUNFALSE), "IDASetSuppressAlg");
  algebraic_test_relaxed_ = relax;
}

void IdaSession::append_sensitivities(double t) {
  std::vector<const double*> s(at(ns_));
  for (int j = 0; j < ns_; ++j) s[at(j)] = N_VGetArrayPointer(yS_[j]);
  sens_out_->append(t, s.data());
}

// IDAReInit and IDASensReInit reset SUNDIALS' counters: they are added before every restart and at the end.
void IdaSession::accumulate_stats() {
  long v = 0;
  IDAGetNumSteps(ida_.get(), &v);
  result_.stats.steps += v;
  IDAGetNumResEvals(ida_.get(), &v);
  result_.stats.residual_evals += v;
  IDAGetNumJacEvals(ida_.get(), &v);
  result_.stats.jacobian_evals += v;
  IDAGetNumNonlinSolvIters(ida_.get(), &v);
  result_.stats.nonlinear_iters += v;
  IDAGetNumErrTestFails(ida_.get(), &v);
  result_.stats.error_test_fails += v;
  if (ns_ > 0) {
    if (IDAGetSensNumErrTestFails(ida_.get(), &v) >= 0) sens_out_->stats.error_test_fails += v;
    if (IDAGetSensNumNonlinSolvIters(ida_.get(), &v) >= 0) sens_out_->stats.nonlinear_iters += v;
  }
}

}  // namespace edrive
