#include "solver/steady_state_solver.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"
#include "solver/klu_factorization.h"
#include "solver/transient_solver.h"

namespace edrive {

// Newton's iteration matrix dF/dy is factorised only when it stops serving: it is kept across iterations and
// across solves (the next operating point starts from the last factorisation), and refreshed at the current
// iterate when a step contracts by less than kSlowContraction on the previous one, when the line search has to
// shorten a step, or when a first step would claim convergence without a measured contraction. A Jacobian costs
// about nine residuals on the gearbox, a chord step one.
constexpr double kSlowContraction = 0.25;

// The state a sensitivity factorisation was taken at: the implicit-function theorem asks for dF/dy at exactly
// this state once per parameter, so the next parameter's solve reuses the factorisation.
struct FactorisedState {
  bool valid = false;
  double t = 0.0;
  std::vector<double> y, p;
  std::vector<int> modes;

  bool matches(const Model& m, const Workspace& ws, double t_now, const std::vector<double>& y_now) const {
    return valid && t == t_now && y == y_now && p == m.parameters().values() && modes == ws.modes();
  }
  void take(const Model& m, const Workspace& ws, double t_now, const std::vector<double>& y_now) {
    valid = true;
    t = t_now;
    y = y_now;
    p = m.parameters().values();
    modes = ws.modes();
  }
};

struct SteadyStateSolver::Impl {
  Impl(Model& m, Workspace& w, const SteadyStateOptions& o)
      : model(m), ws(w), options(o), klu(m.jacobian_pattern()), data(static_cast<std::size_t>(m.jacobian_pattern().nnz())) {}

  void resize(std::size_t n);
  bool refresh(double t, const std::vector<double>& y, std::string& why);
  double chord_step(const std::vector<double>& y);
  double line_search(double t, const std::vector<double>& y, double norm0, double& alpha);
  void finish(double t, std::vector<double>& y, double norm0, SteadyStateResult& res);

  Model& model;
  Workspace& ws;  // the solver's (SteadyStateSolver::workspace_)
  const SteadyStateOptions& options;
  KluFactorization klu;
  bool factored = false;  // klu holds a factorisation of dF/dy at some earlier state
  FactorisedState sensitivity_state;  // valid while klu holds the factorisation sensitivity() took
  std::vector<double> data, zero, F, Ft, dx, trial, row_scale;
};

namespace {
Model& assembled(Model& model) {
  if (!model.assembled()) model.assemble();
  return model;
}
}  // namespace

SteadyStateSolver::SteadyStateSolver(Model& model, SteadyStateOptions options)
    : model_(model), options_(options), workspace_(assembled(model).make_workspace()) {
  impl_ = new Impl(model_, workspace_, options_);
}

SteadyStateSolver::~SteadyStateSolver() { delete impl_; }

namespace {
// Row scale = largest |J_ij| in the row: makes residuals of different units comparable.
void row_scales(const SparsePattern& p, const std::vector<double>& data, std::vector<double>& scale) {
  scale.assign(static_cast<std::size_t>(p.n_rows), 0.0);
  for (int c = 0; c < p.n_cols; ++c)
    for (auto k = p.col_ptr[static_cast<std::size_t>(c)]; k < p.col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
      auto& s = scale[static_cast<std::size_t>(p.row_ind[static_cast<std::size_t>(k)])];
      s = std::max(s, std::abs(data[static_cast<std::size_t>(k)]));
    }
  for (auto& s : scale) s = s > 0.0 ? s : 1.0;
}

double scaled_norm(const std::vector<double>& F, const std::vector<double>& scale) {
  double m = 0.0;
  for (std::size_t i = 0; i < F.size(); ++i) {
    const double v = std::abs(F[i]) / scale[i];
    if (!std::isfinite(v)) return INFINITY;
    m = std::max(m, v);
  }
  return m;
}
}  // namespace

void SteadyStateSolver::Impl::resize(std::size_t n) {
  zero.assign(n, 0.0);
  F.assign(n, 0.0);
  Ft.assign(n, 0.0);
  dx.assign(n, 0.0);
  trial.assign(n, 0.0);
}

// dF/dy at y, its row scales and its factorisation.
bool SteadyStateSolver::Impl::refresh(double t, const std::vector<double>& y, std::string& why) {
  sensitivity_state.valid = false;
  model.jacobian(ws, t, y.data(), zero.data(), 0.0, data.data());
  row_scales(model.jacobian_pattern(), data, row_scale);
  factored = klu.factor(data);
  if (factored) return true;
  const int c = klu.singular_column();
  why = fmt::format("steady-state Jacobian dF/dy is singular{}", c >= 0 ? " at unknown '" + model.unknowns()[static_cast<std::size_t>(c)].name + "'" : std::string());
  return false;
}

// dx = -J^-1 F with the present factorisation; returns its size weighted like IDA's norms (1: the tolerance).
double SteadyStateSolver::Impl::chord_step(const std::vector<double>& y) {
  for (std::size_t i = 0; i < F.size(); ++i) dx[i] = -F[i];
  klu.solve(dx);
  double step = 0.0;
  for (std::size_t i = 0; i < dx.size(); ++i) {
    const double w = options.rtol * std::abs(y[i]) + options.atol * model.unknowns()[i].nominal;
    step = std::max(step, std::abs(dx[i]) / w);
  }
  return step;
}

// Backtracking on the scaled residual: trial = y + alpha dx, Ft = F(trial); returns its scaled norm.
double SteadyStateSolver::Impl::line_search(double t, const std::vector<double>& y, double norm0, double& alpha) {
  alpha = 1.0;
  double norm1 = INFINITY;
  for (int ls = 0; ls < 12; ++ls) {
    for (std::size_t i = 0; i < y.size(); ++i) trial[i] = y[i] + alpha * dx[i];
    model.residual(ws, t, trial.data(), zero.data(), Ft.data());
    norm1 = scaled_norm(Ft, row_scale);
    if (norm1 <= (1.0 - 1e-4 * alpha) * norm0 || norm1 < 1e-14) break;
    alpha *= 0.5;
  }
  return norm1;
}

// A step below the tolerance: converged. The full step is taken unless it raises the residual, which rounding
// can do (e.g. speeds related by a gear ratio that is not exact in binary); then y stays.
void SteadyStateSolver::Impl::finish(double t, std::vector<double>& y, double norm0, SteadyStateResult& res) {
  for (std::size_t i = 0; i < y.size(); ++i) trial[i] = y[i] + dx[i];
  model.residual(ws, t, trial.data(), zero.data(), Ft.data());
  const double norm1 = scaled_norm(Ft, row_scale);
  res.residual_norm = norm0;
  if (norm1 <= norm0) {
    y.swap(trial);
    res.residual_norm = norm1;
  }
}

bool SteadyStateSolver::newton(double t, std::vector<double>& y, SteadyStateResult& res, std::string& why) {
  Impl& m = *impl_;
  m.resize(y.size());
  model_.residual(workspace_, t, y.data(), m.zero.data(), m.F.data());
  bool fresh = false;  // the factorisation is of dF/dy at this y
  if (!m.factored) {
    if (!m.refresh(t, y, why)) return false;
    fresh = true;
  }
  double previous = INFINITY;  // the last accepted step; its ratio to this one is the contraction
  for (int it = 0; it < options_.max_iterations; ++it) {
    res.iterations = it + 1;
    const double norm0 = scaled_norm(m.F, m.row_scale);
    const double step = m.chord_step(y);
    const bool measured = std::isfinite(previous);
    const bool slow = measured && step > kSlowContraction * previous;
    const bool converged = step <= 1.0;
    if (!fresh && (slow || (converged && !measured))) {
      if (!m.refresh(t, y, why)) return false;
      fresh = true;
      continue;
    }
    if (converged) {
      m.finish(t, y, norm0, res);
      return true;
    }
    double alpha = 1.0;
    const double norm1 = m.line_search(t, y, norm0, alpha);
    if (!fresh && (alpha < 1.0 || !std::isfinite(norm1))) {
      if (!m.refresh(t, y, why)) return false;
      fresh = true;
      continue;
    }
    if (!std::isfinite(norm1)) {
      why = fmt::format("Newton iteration {}: residual not finite along the step", it);
      return false;
    }
    y.swap(m.trial);
    m.F.swap(m.Ft);
    res.residual_norm = norm1;
    previous = alpha == 1.0 ? step : INFINITY;
    fresh = false;
    if (norm1 == 0.0) return true;
  }
  why = fmt::format("Newton did not converge in {} iterations (scaled residual {:.3g})", options_.max_iterations,
                    res.residual_norm);
  return false;
}

SteadyStateResult SteadyStateSolver::solve(double t, const std::vector<double>& guess) {
  const int n = model_.size();
  if (static_cast<int>(guess.size()) != n) throw SolverError(fmt::format("steady state: guess has size {}, model has {} unknowns", guess.size(), n));
  SteadyStateResult res;
  res.y = guess;
  std::string why;
  if (newton(t, res.y, res, why)) return res;
  if (!options_.transient_fallback) throw SolverError("steady state of model '" + model_.name() + "' failed: " + why);
  // Fallback: let the dynamics settle from the guess, then polish with Newton.
  res.used_transient_fallback = true;
  res.note = why;
  TransientSolver transient(model_, TransientOptions{});
  std::vector<double> yp0(static_cast<std::size_t>(n), 0.0);
  Result r;
  // The settling transient is a means to the steady state, not a run: its output times are counted in its own
  // workspace, not in this solver's log.
  try {
    r = transient.simulate(t, {t + options_.fallback_duration_s}, guess, yp0);
  } catch (const Error& e) {
    throw SolverError(fmt::format("steady state of model '{}' failed: {}; the transient fallback failed too: {}", model_.name(), why, e.what()));
  }
  // Newton polishes in the modes the transient settled in (and later solves keep them).
  workspace_.modes() = transient.final_modes();
  const auto last = r.num_samples() - 1;
  for (int i = 0; i < n; ++i) res.y[static_cast<std::size_t>(i)] = r.value(last, i);
  std::string why2;
  if (newton(t, res.y, res, why2)) return res;
  throw SolverError(fmt::format("steady state of model '{}' failed: {}; after a {} s settling transient: {}", model_.name(), why,
                                options_.fallback_duration_s, why2));
}

std::vector<double> SteadyStateSolver::sensitivity(double t, const std::vector<double>& y, int param) {
  const int n = model_.size();
  const std::vector<double> zero(static_cast<std::size_t>(n), 0.0);
  Impl& m = *impl_;
  if (!m.sensitivity_state.matches(model_, workspace_, t, y)) {
    m.sensitivity_state.valid = false;
    model_.jacobian(workspace_, t, y.data(), zero.data(), 0.0, m.data.data());
    m.factored = m.klu.factor(m.data);
    if (!m.factored) throw SolverError("sensitivity: steady-state Jacobian is singular");
    m.sensitivity_state.take(model_, workspace_, t, y);
  }
  std::vector<double> rhs(static_cast<std::size_t>(n));
  model_.residual_param_derivative(workspace_, t, y.data(), zero.data(), param, rhs.data());
  for (auto& v : rhs) v = -v;
  impl_->klu.solve(rhs);
  return rhs;
}

}  // namespace edrive
