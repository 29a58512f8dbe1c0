#include "solver/steady_state_solver.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"
#include "solver/klu_factorization.h"
#include "solver/transient_solver.h"

namespace edrive {

struct SteadyStateSolver::Impl {
  explicit Impl(const SparsePattern& p) : klu(p), data(static_cast<std::size_t>(p.nnz())) {}
  KluFactorization klu;
  std::vector<double> data;
  std::vector<double> F, row_scale;
};

namespace {
Model& assembled(Model& model) {
  if (!model.assembled()) model.assemble();
  return model;
}
}  // namespace

SteadyStateSolver::SteadyStateSolver(Model& model, SteadyStateOptions options)
    : model_(model), options_(options), workspace_(assembled(model).make_workspace()) {
  impl_ = new Impl(model_.jacobian_pattern());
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

bool SteadyStateSolver::newton(double t, std::vector<double>& y, SteadyStateResult& res, std::string& why) {
  const int n = model_.size();
  const std::vector<double> zero(static_cast<std::size_t>(n), 0.0);
  auto& F = impl_->F;
  F.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<double> dx(static_cast<std::size_t>(n)), trial(static_cast<std::size_t>(n)), Ft(static_cast<std::size_t>(n));
  model_.residual(workspace_, t, y.data(), zero.data(), F.data());
  for (int it = 0; it < options_.max_iterations; ++it) {
    model_.jacobian(workspace_, t, y.data(), zero.data(), 0.0, impl_->data.data());
    row_scales(model_.jacobian_pattern(), impl_->data, impl_->row_scale);
    const double norm0 = scaled_norm(F, impl_->row_scale);
    if (!impl_->klu.factor(impl_->data)) {
      const int c = impl_->klu.singular_column();
      why = fmt::format("steady-state Jacobian dF/dy is singular{}", c >= 0 ? " at unknown '" + model_.unknowns()[static_cast<std::size_t>(c)].name + "'" : std::string());
      return false;
    }
    for (int i = 0; i < n; ++i) dx[static_cast<std::size_t>(i)] = -F[static_cast<std::size_t>(i)];
    impl_->klu.solve(dx);
    // Step size test (weighted, like IDA's norms).
    double step = 0.0;
    for (int i = 0; i < n; ++i) {
      const double w = options_.rtol * std::abs(y[static_cast<std::size_t>(i)]) + options_.atol * model_.unknowns()[static_cast<std::size_t>(i)].nominal;
      step = std::max(step, std::abs(dx[static_cast<std::size_t>(i)]) / w);
    }
    // Backtracking line search on the scaled residual.
    double alpha = 1.0;
    double norm1 = INFINITY;
    for (int ls = 0; ls < 12; ++ls) {
      for (int i = 0; i < n; ++i) trial[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(i)] + alpha * dx[static_cast<std::size_t>(i)];
      model_.residual(workspace_, t, trial.data(), zero.data(), Ft.data());
      norm1 = scaled_norm(Ft, impl_->row_scale);
      if (norm1 <= (1.0 - 1e-4 * alpha) * norm0 || norm1 < 1e-14) break;
      alpha *= 0.5;
    }
    if (!std::isfinite(norm1)) {
      why = fmt::format("Newton iteration {}: residual not finite along the step", it);
      return false;
    }
    // A Newton step below the tolerance means converged, even where rounding (e.g. speeds related by a gear ratio
    // that is not exact in binary) keeps the line search from accepting the full step.
    if (step <= 1.0) {
      if (alpha < 1.0 && norm1 > norm0) {  // keep the better of the two points
        res.iterations = it + 1;
        res.residual_norm = norm0;
        return true;
      }
      y.swap(trial);
      F.swap(Ft);
      res.iterations = it + 1;
      res.residual_norm = norm1;
      return true;
    }
    y.swap(trial);
    F.swap(Ft);
    res.iterations = it + 1;
    res.residual_norm = norm1;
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
  model_.jacobian(workspace_, t, y.data(), zero.data(), 0.0, impl_->data.data());
  if (!impl_->klu.factor(impl_->data)) throw SolverError("sensitivity: steady-state Jacobian is singular");
  std::vector<double> rhs(static_cast<std::size_t>(n));
  model_.residual_param_derivative(workspace_, t, y.data(), zero.data(), param, rhs.data());
  for (auto& v : rhs) v = -v;
  impl_->klu.solve(rhs);
  return rhs;
}

}  // namespace edrive
