#include "solver/transient_solver.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lib/error.h"
#include "solver/ida_session.h"

namespace edrive {

namespace {

void check_start_vectors(const std::vector<double>& y0, const std::vector<double>& yp0, int n) {
  if (static_cast<int>(y0.size()) != n || static_cast<int>(yp0.size()) != n)
    throw SolverError(fmt::format("initial vectors have size {} / {}, model has {} unknowns", y0.size(), yp0.size(), n));
}

void check_output_times(double t0, const std::vector<double>& output_times) {
  for (std::size_t k = 0; k < output_times.size(); ++k) {
    const double prev = k == 0 ? t0 : output_times[k - 1];
    if (!(output_times[k] > prev)) throw InputError(fmt::format("output times must be strictly increasing after t0 = {} (entry {} = {})", t0, k, output_times[k]));
  }
}

}  // namespace

TransientSolver::TransientSolver(Model& model, TransientOptions options) : model_(model), options_(options) {
  if (!model_.assembled()) model_.assemble();
}

TransientSolver::~TransientSolver() = default;

std::vector<double> TransientSolver::grid(double t0, double stop, double interval) {
  if (!(interval > 0.0) || !(stop > t0)) throw InputError(fmt::format("output grid: need stop > start and interval > 0 (got start {}, stop {}, interval {})", t0, stop, interval));
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor((stop - t0) / interval + 1e-9));
  for (long k = 1; k <= n; ++k) out.push_back(t0 + static_cast<double>(k) * interval);
  if (out.empty() || out.back() < stop - 1e-12 * std::max(1.0, std::abs(stop))) out.push_back(stop);
  return out;
}

void TransientSolver::enable_sensitivities(std::vector<int> param_indices, SensitivityOptions options) {
  const ParameterSet& ps = model_.parameters();
  if (param_indices.empty()) throw ModelError("enable_sensitivities: no parameters given (use disable_sensitivities())");
  for (std::size_t j = 0; j < param_indices.size(); ++j) {
    const int p = param_indices[j];
    if (p < 0 || static_cast<std::size_t>(p) >= ps.size())
      throw ModelError(fmt::format("enable_sensitivities: parameter index {} (entry {}) is out of range: model '{}' has {} parameters",
                                   p, j, model_.name(), ps.size()));
    for (std::size_t k = 0; k < j; ++k)
      if (param_indices[k] == p)
        throw ModelError(fmt::format("enable_sensitivities: parameter '{}' is listed twice (entries {} and {})", ps.info(p).name, k, j));
  }
  const std::size_t n = static_cast<std::size_t>(model_.size());
  if (!options.initial.empty()) {
    if (options.initial.size() != param_indices.size())
      throw ModelError(fmt::format("enable_sensitivities: {} initial sensitivity vectors for {} parameters", options.initial.size(),
                                   param_indices.size()));
    for (std::size_t j = 0; j < param_indices.size(); ++j)
      if (options.initial[j].size() != n)
        throw ModelError(fmt::format("enable_sensitivities: initial sensitivity for parameter '{}' has size {}, model has {} unknowns",
                                     ps.info(param_indices[j]).name, options.initial[j].size(), n));
  }
  sens_params_ = std::move(param_indices);
  sens_options_ = std::move(options);
}

void TransientSolver::enable_sensitivities(const std::vector<std::string>& param_names, SensitivityOptions options) {
  const ParameterSet& ps = model_.parameters();
  std::vector<int> idx;
  idx.reserve(param_names.size());
  for (const std::string& name : param_names) {
    if (!ps.contains(name)) {
      // Suggest the parameters of the same component (the part before the last '.').
      const auto dot = name.rfind('.');
      const std::string prefix = dot == std::string::npos ? std::string() : name.substr(0, dot + 1);
      std::vector<std::string> close;
      for (std::size_t i = 0; i < ps.size() && close.size() < 8; ++i) {
        const std::string& other = ps.info(static_cast<int>(i)).name;
        if (!prefix.empty() && other.compare(0, prefix.size(), prefix) == 0) close.push_back(other);
      }
      throw ModelError(fmt::format("enable_sensitivities: model '{}' has no parameter '{}'{}", model_.name(), name,
                                   close.empty() ? std::string() : fmt::format(" (parameters of that component: {})", fmt::join(close, ", "))));
    }
    idx.push_back(ps.index_of(name));
  }
  enable_sensitivities(std::move(idx), std::move(options));
}

void TransientSolver::disable_sensitivities() {
  sens_params_.clear();
  sens_options_ = {};
  sens_result_ = {};
}

Result TransientSolver::simulate(double t0, const std::vector<double>& output_times) {
  return simulate(t0, output_times, model_.start_values(), std::vector<double>(static_cast<std::size_t>(model_.size()), 0.0));
}

Result TransientSolver::simulate(double t0, const std::vector<double>& output_times, std::vector<double> y0,
                                 std::vector<double> yp0) {
  check_start_vectors(y0, yp0, model_.size());
  check_output_times(t0, output_times);
  // The session's fresh workspace starts the run from the declared initial modes, whatever an earlier run left.
  IdaSession session(model_, options_, t0, y0, yp0);
  if (sens_params_.empty()) sens_result_ = {};
  else session.enable_sensitivities(sens_params_, sens_options_, sens_result_);
  session.start(output_times);
  y0_consistent_ = session.y();
  yp0_consistent_ = session.yp();
  for (const double t_out : output_times) {
    // Advance to t_out: a root, a corrector failure or a failed first step stops IDAS on the way.
    IdaStep step;
    while ((step = session.step_to(t_out)) != IdaStep::reached_output) {
      if (step == IdaStep::root) session.on_root(t_out);
      else if (step == IdaStep::corrector_failure) session.on_conv_fail(t_out);
      else session.on_first_step_error_fail();
    }
    session.record_output(t_out);
  }
  Result result = session.finish();
  final_modes_ = session.workspace().modes();
  return result;
}

}  // namespace edrive
