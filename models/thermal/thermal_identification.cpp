#include "models/thermal/thermal_identification.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/Dense>
#include <fmt/format.h>

#include "lib/error.h"
#include "models/diagnose/confounding.h"
#include "models/diagnose/seeded_random.h"
#include "models/thermal/effective_sample_size.h"

namespace edrive::thermal {

std::vector<FitParameter> fit_parameter_set(const std::string& which) {
  const std::vector<std::string> alpha{"steel_to_oil.alpha0", "oil_to_housing.alpha", "housing_to_ambient.alpha"};
  const std::vector<std::string> mass{"steel.C", "oil.V_fill", "housing.C"};
  std::vector<FitParameter> out;
  if (which != "alpha" && which != "alpha+mass")
    throw InputError(fmt::format("unknown parameter set '{}' (alpha | alpha+mass)", which));
  for (const auto& n : alpha) out.push_back({n, {}, {}, {}});
  if (which == "alpha+mass")
    for (const auto& n : mass) out.push_back({n, {}, {}, {}});
  return out;
}

std::string resolve_fit_parameter(const ThermalBench& bench, const std::string& name) {
  std::vector<std::string> valid = bench.nodes().alpha_params;
  valid.insert(valid.end(), bench.nodes().capacity_params.begin(), bench.nodes().capacity_params.end());
  std::vector<std::string> hits;
  for (const auto& v : valid) {
    if (v == name) return v;
    if (v.size() > name.size() && v.compare(v.size() - name.size(), name.size(), name) == 0 && v[v.size() - name.size() - 1] == '.')
      hits.push_back(v);
  }
  if (hits.size() == 1) return hits.front();
  if (hits.size() > 1)
    throw InputError(fmt::format("parameter '{}' is ambiguous: {}", name, fmt::join(hits, ", ")));
  throw InputError(fmt::format("unknown parameter '{}' (the thermal network's fit parameters: {})", name, fmt::join(valid, ", ")));
}

std::vector<std::pair<std::string, double>> IdentificationResult::values() const {
  std::vector<std::pair<std::string, double>> v;
  for (const auto& p : params) v.push_back({p.name, p.value});
  return v;
}

namespace {

// Intercept at t0 of the least-squares line through the first m samples of the measured oil temperature.
double estimate_start_temperature(const BenchRun& run, int samples) {
  const std::size_t m = std::min<std::size_t>(run.time_s.size(), static_cast<std::size_t>(std::max(1, samples)));
  if (m < 3) return run.oil_temp_C.front();
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double t = run.time_s[i] - run.time_s.front(), y = run.oil_temp_C[i];
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
  }
  const double dm = static_cast<double>(m), den = dm * stt - st * st;
  if (!(den > 0.0)) return sy / dm;
  const double slope = (dm * sty - st * sy) / den;
  return (sy - slope * st) / dm;
}

// Mean, std, max |d|, RMS and lag-1 autocorrelation of deviations (one run's, or several runs' concatenated
// with `breaks` = the first index of every run after the first: no lag pair across runs).
RunDeviation deviation_stats(const std::vector<double>& d, const std::vector<std::size_t>& starts_of_runs) {
  RunDeviation s;
  s.samples = d.size();
  if (d.empty()) return s;
  double sum = 0.0, sum2 = 0.0;
  for (double v : d) {
    sum += v;
    sum2 += v * v;
    s.max_abs_C = std::max(s.max_abs_C, std::abs(v));
  }
  const double n = static_cast<double>(d.size());
  s.mean_C = sum / n;
  s.rms_C = std::sqrt(sum2 / n);
  double var = 0.0;
  for (double v : d) var += (v - s.mean_C) * (v - s.mean_C);
  s.std_C = std::sqrt(var / std::max(1.0, n - 1.0));
  // Lag-1 autocorrelation about each run's own mean.
  std::vector<std::size_t> bounds = starts_of_runs;
  if (bounds.empty() || bounds.front() != 0) bounds.insert(bounds.begin(), 0);
  bounds.push_back(d.size());
  double num = 0.0, den = 0.0;
  for (std::size_t b = 0; b + 1 < bounds.size(); ++b) {
    const std::size_t lo = bounds[b], hi = bounds[b + 1];
    if (hi <= lo) continue;
    double m = 0.0;
    for (std::size_t i = lo; i < hi; ++i) m += d[i];
    m /= static_cast<double>(hi - lo);
    for (std::size_t i = lo; i < hi; ++i) {
      den += (d[i] - m) * (d[i] - m);
      if (i + 1 < hi) num += (d[i] - m) * (d[i + 1] - m);
    }
  }
  s.lag1_autocorrelation = den > 0.0 ? num / den : 0.0;
  return s;
}

std::string short_name(const std::string& full) {
  // "thermal_bench.thermal.oil_to_housing.alpha" -> "oil_to_housing.alpha" (the last two components)
  const auto last = full.rfind('.');
  if (last == std::string::npos || last == 0) return full;
  const auto dot = full.rfind('.', last - 1);
  return dot == std::string::npos ? full : full.substr(dot + 1);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

struct ThermalFitProblem::RunBenches {
  BenchRun run;
  double start_temp_C = 0.0;
  std::unique_ptr<ThermalBench> plain, sens;
};

ThermalFitProblem::ThermalFitProblem(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs,
                                     const IdentificationOptions& options)
    : options_(options) {
  if (runs.empty()) throw InputError("identify: no bench runs given");
  if (!(options_.sigma_C > 0.0) || !std::isfinite(options_.sigma_C))
    throw InputError(fmt::format("identify: sigma must be finite and > 0 (got {})", options_.sigma_C));
  if (options_.starts < 1) throw InputError(fmt::format("identify: the number of starts must be >= 1 (got {})", options_.starts));
  if (options_.params.empty()) options_.params = fit_parameter_set("alpha");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& run = runs[i];
    const std::string what = run.source.empty() ? fmt::format("run {}", i + 1) : run.source;
    validate_bench_run(run, what);
    if (!run.has_measured_oil())
      throw InputError(fmt::format("identify: {} has no measured oil temperature (column oil_temp_C): nothing to fit", what));
    if (run.time_s.size() < options_.params.size() + 2)
      throw InputError(fmt::format("identify: {} has {} samples, too few for {} parameters", what, run.time_s.size(),
                                   options_.params.size()));
  }
  // One bench per run (the residual-only one now, the sensitivity one when first needed).
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto rb = std::make_unique<RunBenches>();
    rb->run = runs[i];
    if (rb->run.source.empty()) rb->run.source = fmt::format("run {}", i + 1);
    rb->start_temp_C = options_.start_temp_C ? *options_.start_temp_C : estimate_start_temperature(rb->run, options_.start_samples);
    ThermalBenchOptions bo = options_.bench;
    bo.start_temp_C = rb->start_temp_C;
    bo.sensitivity_params.clear();
    bo.output_interval_s = 0.0;  // the run's own samples
    bo.energy_meters = false;
    rb->plain = std::make_unique<ThermalBench>(spec, rb->run, bo);
    n_ += rb->run.time_s.size() - 1;
    benches_.push_back(std::move(rb));
  }
  std::set<std::string> seen;
  for (const auto& fp : options_.params) {
    const std::string full = resolve_fit_parameter(*benches_.front()->plain, fp.name);
    if (!seen.insert(full).second) throw InputError(fmt::format("identify: parameter '{}' is given twice", full));
    const double nominal = benches_.front()->plain->parameter(full);
    const double x0 = fp.start.value_or(nominal), lo = fp.lower.value_or(nominal / 10.0), hi = fp.upper.value_or(nominal * 10.0);
    if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi))
      throw InputError(fmt::format("identify: parameter '{}': bounds {} .. {} must be positive and increasing", full, lo, hi));
    if (!(x0 >= lo && x0 <= hi))
      throw InputError(fmt::format("identify: parameter '{}': start {} is outside its bounds {} .. {}", full, x0, lo, hi));
    names_.push_back(full);
    start_.push_back(x0);
    lower_.push_back(lo);
    upper_.push_back(hi);
  }
  // The sensitivity benches.
  for (auto& rb : benches_) {
    ThermalBenchOptions bo = options_.bench;
    bo.start_temp_C = rb->start_temp_C;
    bo.sensitivity_params = names_;
    bo.output_interval_s = 0.0;
    bo.energy_meters = false;
    rb->sens = std::make_unique<ThermalBench>(spec, rb->run, bo);
  }
}

ThermalFitProblem::~ThermalFitProblem() = default;

WarningLog ThermalFitProblem::warnings() const {
  WarningLog all;
  for (const auto& rb : benches_)
    for (ThermalBench* bench : {rb->plain.get(), rb->sens.get()})
      if (bench != nullptr) all.merge(bench->warning_log());
  return all;
}

void ThermalFitProblem::evaluate(const std::vector<double>& p, std::vector<double>& r, std::vector<double>* J) {
  const std::size_t k = names_.size();
  if (p.size() != k) throw InputError(fmt::format("identify: {} parameter values for {} parameters", p.size(), k));
  r.assign(n_, 0.0);
  if (J) J->assign(n_ * k, 0.0);
  // The last evaluation is kept: Ceres asks for the Jacobian at a point whose residuals it has just had, and
  // the covariance pass repeats the optimum.
  if (p == cache_p_ && (cache_has_J_ || !J)) {
    r = cache_r_;
    if (J) *J = cache_J_;
    return;
  }
  std::size_t off = 0;
  for (auto& rb : benches_) {
    ThermalBench& bench = J ? *rb->sens : *rb->plain;
    for (std::size_t j = 0; j < k; ++j) bench.set_parameter(names_[j], p[j]);
    const ThermalRunResult res = bench.simulate();
    ++simulations_;
    if (J) ++sensitivity_simulations_;
    const auto& oil = res.temperature("oil");
    const std::size_t N = rb->run.time_s.size();
    if (oil.size() != N) throw ModelError(fmt::format("identify: {}: {} simulated samples for {} measured", rb->run.source, oil.size(), N));
    for (std::size_t i = 1; i < N; ++i) {
      const std::size_t row = off + i - 1;
      r[row] = (oil[i] - rb->run.oil_temp_C[i]) / options_.sigma_C;
      if (J)
        for (std::size_t j = 0; j < k; ++j) (*J)[row * k + j] = res.oil_temp_sensitivity[j][i] / options_.sigma_C;
    }
    off += N - 1;
  }
  cache_p_ = p;
  cache_r_ = r;
  cache_has_J_ = J != nullptr;
  if (J) cache_J_ = *J;
  else cache_J_.clear();
}

double ThermalFitProblem::objective(const std::vector<double>& p, std::vector<double>* gradient) {
  std::vector<double> r, J;
  evaluate(p, r, gradient ? &J : nullptr);
  double F = 0.0;
  for (double v : r) F += v * v;
  if (gradient) {
    const std::size_t k = names_.size();
    gradient->assign(k, 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < k; ++j) (*gradient)[j] += 2.0 * J[i * k + j] * r[i];
  }
  return F;
}

std::vector<RunDeviation> ThermalFitProblem::deviations(const std::vector<double>& p) {
  std::vector<double> r;
  evaluate(p, r, nullptr);
  std::vector<RunDeviation> out;
  std::size_t off = 0;
  for (const auto& rb : benches_) {
    const std::size_t m = rb->run.time_s.size() - 1;
    std::vector<double> d(r.begin() + static_cast<long>(off), r.begin() + static_cast<long>(off + m));
    for (double& v : d) v *= options_.sigma_C;
    RunDeviation s = deviation_stats(d, {});
    s.source = rb->run.source;
    s.start_temp_C = rb->start_temp_C;
    out.push_back(s);
    off += m;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------

namespace {

// The bounds by a smooth transform of the log-scaled parameters (the problem Ceres sees is unconstrained):
//   ln p = a + (b - a) s(z),  s(z) = 1 / (1 + e^-z),  a = ln lower, b = ln upper
// so dr/dz = dr/dp p (b - a) s (1 - s). Inside the box this is a log scaling (a relative step in p); towards a
// bound the step shrinks smoothly. (Ceres' own bounds project the step and add a line search with a gradient,
// i.e. a sensitivity run, per trial point: three times the cost on this problem.)
struct BoundedLogScale {
  std::vector<double> a, b;
  explicit BoundedLogScale(const ThermalFitProblem& problem) {
    for (std::size_t j = 0; j < problem.num_params(); ++j) {
      a.push_back(std::log(problem.lower()[j]));
      b.push_back(std::log(problem.upper()[j]));
    }
  }
  static double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }
  double p(std::size_t j, double z) const { return std::exp(a[j] + (b[j] - a[j]) * sigmoid(z)); }
  double dp_dz(std::size_t j, double z) const {
    const double sg = sigmoid(z);
    return p(j, z) * (b[j] - a[j]) * sg * (1.0 - sg);
  }
  double z(std::size_t j, double pj) const {
    const double u = std::clamp((std::log(pj) - a[j]) / (b[j] - a[j]), 1e-6, 1.0 - 1e-6);
    return std::log(u / (1.0 - u));
  }
};

class BoundedCost final : public ceres::CostFunction {
 public:
  BoundedCost(ThermalFitProblem& problem, const BoundedLogScale& scale, bool speculative)
      : problem_(problem), scale_(scale), speculative_(speculative) {
    set_num_residuals(static_cast<int>(problem.num_residuals()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(problem.num_params()));
  }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const std::size_t k = problem_.num_params(), n = problem_.num_residuals();
    std::vector<double> p(k);
    for (std::size_t j = 0; j < k; ++j) p[j] = scale_.p(j, x[0][j]);
    const bool want_J = jacobians != nullptr && jacobians[0] != nullptr;
    try {
      std::vector<double> r, J;
      // Speculative: a trial point is evaluated with the sensitivities, so the Jacobian Ceres asks for once the
      // step is accepted comes from the kept evaluation (most LM steps are accepted here).
      problem_.evaluate(p, r, want_J || speculative_ ? &J : nullptr);
      std::copy(r.begin(), r.end(), residuals);
      if (want_J)
        for (std::size_t j = 0; j < k; ++j) {
          const double d = scale_.dp_dz(j, x[0][j]);
          for (std::size_t i = 0; i < n; ++i) jacobians[0][i * k + j] = J[i * k + j] * d;
        }
      return true;
    } catch (const Error&) {
      return false;  // Ceres shortens the step
    }
  }

 private:
  ThermalFitProblem& problem_;
  const BoundedLogScale& scale_;
  bool speculative_;
};

StartOutcome solve_from(ThermalFitProblem& problem, const std::vector<double>& start, int max_iterations, bool speculative) {
  const std::size_t k = problem.num_params();
  const BoundedLogScale scale(problem);
  StartOutcome out;
  out.start = start;
  std::vector<double> z(k);
  for (std::size_t j = 0; j < k; ++j) z[j] = scale.z(j, start[j]);
  ceres::Problem cp;
  cp.AddResidualBlock(new BoundedCost(problem, scale, speculative), nullptr, z.data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  // Converged when the cost changes by less than 1e-6 relative or the step by less than 1e-6 (relative in z):
  // far below the standard errors (percent), and it spares the shrinking trial steps of a tighter tolerance.
  so.function_tolerance = 1e-6;
  so.parameter_tolerance = 1e-6;
  so.gradient_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &cp, &summary);
  out.usable = summary.IsSolutionUsable();
  out.cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.report = summary.BriefReport();
  out.final.resize(k);
  for (std::size_t j = 0; j < k; ++j) out.final[j] = scale.p(j, z[j]);
  return out;
}

}  // namespace

IdentificationResult identify(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs, const IdentificationOptions& options) {
  const auto t_wall = std::chrono::steady_clock::now();
  ThermalFitProblem problem(spec, runs, options);
  const IdentificationOptions& opt = problem.options();
  const std::size_t k = problem.num_params(), n = problem.num_residuals();
  IdentificationResult res;

  // Multi-start: the given start, then seeded log-uniform draws around it (clamped into the bounds).
  for (int s = 0; s < opt.starts; ++s) {
    std::vector<double> x0 = problem.start();
    if (s > 0) {
      std::mt19937_64 rng = diagnose::seeded_stream(opt.seed, static_cast<std::uint64_t>(s));
      const double w = std::log(std::max(opt.start_spread, 1.0));
      for (std::size_t j = 0; j < k; ++j) {
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
        x0[j] = std::clamp(x0[j] * std::exp(w * (2.0 * u - 1.0)), problem.lower()[j], problem.upper()[j]);
      }
    }
    res.starts.push_back(solve_from(problem, x0, opt.max_iterations, opt.speculative_sensitivities));
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < res.starts.size(); ++s)
    if (res.starts[s].usable && res.starts[s].cost < best) {
      best = res.starts[s].cost;
      res.best_start = s;
    }
  if (!std::isfinite(best)) throw SolverError("identify: no start gave a usable solution: " + res.starts.front().report);
  const std::vector<double> p = res.starts[res.best_start].final;

  // Covariance, autocorrelation, collinearity at the optimum.
  std::vector<double> r, Jv;
  problem.evaluate(p, r, &Jv);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jm(Jv.data(), static_cast<long>(n),
                                                                                                  static_cast<long>(k));
  res.n = n;
  for (double v : r) res.rss += v * v;
  const double s2 = res.rss / static_cast<double>(n - k);
  res.residual_std_C = std::sqrt(s2) * opt.sigma_C;
  // In relative (log) units first: the columns of J differ by many orders of magnitude (d T / d V_fill in K/m3
  // against d T / d alpha), and a pseudo-inverse of the raw J^T J would cut the small directions off.
  const Eigen::VectorXd pv = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<long>(k));
  const Eigen::MatrixXd Js = Jm * pv.asDiagonal();
  const Eigen::MatrixXd JtJ = Js.transpose() * Js;
  const Eigen::MatrixXd cov_rel = s2 * JtJ.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd cov = pv.asDiagonal() * cov_rel * pv.asDiagonal();

  std::vector<double> d(r);
  for (double& v : d) v *= opt.sigma_C;
  std::vector<std::size_t> run_starts;
  {
    std::size_t off = 0;
    for (const auto& run : runs) {
      run_starts.push_back(off);
      off += run.time_s.size() - 1;
    }
  }
  res.runs = problem.deviations(p);  // (from the kept evaluation)
  const RunDeviation pooled = deviation_stats(d, run_starts);
  res.lag1_autocorrelation = pooled.lag1_autocorrelation;
  res.n_eff = effective_sample_size(static_cast<double>(n), res.lag1_autocorrelation);
  res.se_inflation = std::sqrt(static_cast<double>(n) / res.n_eff);

  res.correlation.assign(k, std::vector<double>(k, 0.0));
  for (std::size_t j = 0; j < k; ++j) {
    ParameterEstimate e;
    e.name = problem.names()[j];
    e.value = p[j];
    e.start = problem.start()[j];
    e.lower = problem.lower()[j];
    e.upper = problem.upper()[j];
    e.se = std::sqrt(std::max(0.0, cov(static_cast<long>(j), static_cast<long>(j))));
    e.se_ac = e.se * res.se_inflation;
    e.relative_se_ac = e.se_ac / e.value;
    e.on_bound = e.value <= e.lower * 1.0001 || e.value >= e.upper * 0.9999;
    res.params.push_back(e);
  }
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) {
      const double den = res.params[a].se * res.params[b].se;
      res.correlation[a][b] = den > 0.0 ? cov(static_cast<long>(a), static_cast<long>(b)) / den : (a == b ? 1.0 : 0.0);
    }
  std::vector<int> cols(k);
  std::iota(cols.begin(), cols.end(), 0);
  res.collinearity_index = diagnose::collinearity_index(Eigen::MatrixXd(Jm), cols);
  res.collinearity_verdict = res.collinearity_index > opt.collinearity_limit     ? "not identifiable"
                             : res.collinearity_index > opt.collinearity_warning ? "warning"
                                                                                  : "ok";

  // Warnings and the identifiability sentence.
  double max_corr = 0.0;
  std::size_t ca = 0, cb = 0;
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b) {
      const double c = res.correlation[a][b];
      if (std::abs(c) > std::abs(max_corr)) {
        max_corr = c;
        ca = a;
        cb = b;
      }
      if (std::abs(c) > opt.correlation_warning)
        res.warnings.push_back(fmt::format("'{}' and '{}' are correlated {:+.3f}: the data determine a combination of the two, "
                                           "not each",
                                           short_name(res.params[a].name), short_name(res.params[b].name), c));
    }
  std::vector<std::string> poor;
  for (const auto& e : res.params) {
    if (e.on_bound) res.warnings.push_back(fmt::format("'{}' = {:.4g} sits on its bound", short_name(e.name), e.value));
    if (e.relative_se_ac > opt.relative_se_warning) poor.push_back(short_name(e.name));
  }
  if (!poor.empty())
    res.warnings.push_back(fmt::format("relative standard error above {:.0f} %: {}", 100.0 * opt.relative_se_warning, fmt::join(poor, ", ")));
  if (res.collinearity_index > opt.collinearity_warning)
    res.warnings.push_back(fmt::format("collinearity index {:.1f} ({}: above {:g} warn, above {:g} not identifiable)",
                                       res.collinearity_index, res.collinearity_verdict, opt.collinearity_warning, opt.collinearity_limit));
  if (res.lag1_autocorrelation > 0.5)
    res.warnings.push_back(fmt::format("the residuals are strongly autocorrelated (lag-1 {:.2f}, n_eff {:.0f} of {}): the model "
                                       "misses a slow effect; the standard errors are inflated by {:.1f}",
                                       res.lag1_autocorrelation, res.n_eff, n, res.se_inflation));
  // Other starts that end on a different point at (nearly) the same cost: a flat valley.
  for (std::size_t s = 0; s < res.starts.size(); ++s) {
    const auto& st = res.starts[s];
    if (s == res.best_start || !st.usable) continue;
    bool differs = false;
    for (std::size_t j = 0; j < k; ++j)
      differs = differs || std::abs(st.final[j] - p[j]) > 2.0 * std::max(res.params[j].se_ac, 1e-12);
    if (differs && 2.0 * (st.cost - best) < 1.0)
      res.warnings.push_back(fmt::format("start {} ends at a different point with the same cost (within 1 chi2 unit): a flat valley",
                                         s + 1));
  }
  {
    std::string what;
    if (res.collinearity_verdict == "not identifiable")
      what = fmt::format("not identifiable from these runs: collinearity index {:.1f} > {:g}", res.collinearity_index, opt.collinearity_limit);
    else if (res.collinearity_verdict == "warning")
      what = fmt::format("only borderline identifiable from these runs: collinearity index {:.1f} (warning above {:g}, "
                         "not identifiable above {:g})",
                         res.collinearity_index, opt.collinearity_warning, opt.collinearity_limit);
    else if (!poor.empty() || std::abs(max_corr) > opt.correlation_warning)
      what = fmt::format("borderline identifiable from these runs: collinearity index {:.1f} is below {:g}, but {}", res.collinearity_index,
                         opt.collinearity_warning,
                         poor.empty() ? fmt::format("'{}' and '{}' are correlated {:+.2f}", short_name(res.params[ca].name),
                                                    short_name(res.params[cb].name), max_corr)
                                      : fmt::format("{} {} determined to no better than {:.0f} %", fmt::join(poor, ", "),
                                                    poor.size() == 1 ? "is" : "are", 100.0 * opt.relative_se_warning));
    else
      what = fmt::format("identifiable from these runs: collinearity index {:.1f} (<= {:g})", res.collinearity_index, opt.collinearity_warning);
    if (k >= 2)
      what += fmt::format("; largest correlation {:+.2f} ('{}' vs '{}')", max_corr, short_name(res.params[ca].name),
                          short_name(res.params[cb].name));
    bool inner = false;  // the steel -> oil or oil -> housing coefficient is fitted
    for (const auto& e : res.params)
      inner = inner || e.name.find("steel_to_oil") != std::string::npos || e.name.find("oil_to_housing") != std::string::npos;
    what += ".";
    if (inner)
      what += " The oil temperature alone sees the steel -> oil and oil -> housing coefficients only through short "
              "transients (time constants of seconds to tens of seconds against ~20 min for the housing -> ambient "
              "path), so they are determined jointly with it, not each on its own: a steel or housing temperature, or "
              "sharper load steps, would separate them.";
    res.identifiability = "The parameter set is " + what;
  }
  res.simulations = problem.simulations();
  res.sensitivity_simulations = problem.sensitivity_simulations();
  res.model_warnings = problem.warnings();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return res;
}

RunDeviation evaluate_run(const gearbox::GearboxSpec& spec, const BenchRun& run, const std::vector<std::pair<std::string, double>>& values,
                          const IdentificationOptions& options) {
  if (!run.has_measured_oil())
    throw InputError(fmt::format("validate: {} has no measured oil temperature (column oil_temp_C)", run.source.empty() ? "the run" : run.source));
  BenchRun in = run;
  if (in.source.empty()) in.source = "held-out run";
  ThermalBenchOptions bo = options.bench;
  bo.start_temp_C = options.start_temp_C ? *options.start_temp_C : estimate_start_temperature(in, options.start_samples);
  bo.sensitivity_params.clear();
  bo.output_interval_s = 0.0;
  bo.energy_meters = false;
  ThermalBench bench(spec, in, bo);
  for (const auto& [name, value] : values) bench.set_parameter(resolve_fit_parameter(bench, name), value);
  const ThermalRunResult res = bench.simulate();
  const auto& oil = res.temperature("oil");
  if (oil.size() != in.time_s.size())
    throw ModelError(fmt::format("validate: {}: {} simulated samples for {} measured", in.source, oil.size(), in.time_s.size()));
  std::vector<double> d;
  for (std::size_t i = 1; i < oil.size(); ++i) d.push_back(oil[i] - in.oil_temp_C[i]);
  RunDeviation s = deviation_stats(d, {});
  s.source = in.source;
  s.start_temp_C = *bo.start_temp_C;
  return s;
}

std::vector<ValidationFold> leave_one_run_out(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs,
                                              const IdentificationOptions& options, const std::vector<std::size_t>& held_out) {
  if (runs.size() < 2) throw InputError(fmt::format("leave-one-run-out validation needs at least two runs (got {})", runs.size()));
  for (std::size_t h : held_out)
    if (h >= runs.size()) throw InputError(fmt::format("leave-one-run-out: run index {} out of range (0 .. {})", h, runs.size() - 1));
  std::vector<ValidationFold> folds;
  for (std::size_t h = 0; h < runs.size(); ++h) {
    if (!held_out.empty() && std::find(held_out.begin(), held_out.end(), h) == held_out.end()) continue;
    std::vector<BenchRun> fit_runs;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (i != h) fit_runs.push_back(runs[i]);
    const IdentificationResult fit = identify(spec, fit_runs, options);
    ValidationFold f;
    f.held_out = runs[h].source.empty() ? fmt::format("run {}", h + 1) : runs[h].source;
    f.values = fit.values();
    for (const auto& e : fit.params) f.se_ac.push_back(e.se_ac);
    f.collinearity_index = fit.collinearity_index;
    // Pooled deviation of the fitted runs.
    double n = 0.0, sum = 0.0, sum2 = 0.0, mx = 0.0;
    for (const auto& rd : fit.runs) {
      const double m = static_cast<double>(rd.samples);
      n += m;
      sum += rd.mean_C * m;
      sum2 += rd.rms_C * rd.rms_C * m;
      mx = std::max(mx, rd.max_abs_C);
    }
    f.fit.source = "fitted runs";
    f.fit.samples = static_cast<std::size_t>(n);
    f.fit.mean_C = sum / n;
    f.fit.rms_C = std::sqrt(sum2 / n);
    f.fit.std_C = std::sqrt(std::max(0.0, sum2 / n - f.fit.mean_C * f.fit.mean_C));
    f.fit.max_abs_C = mx;
    f.fit.lag1_autocorrelation = fit.lag1_autocorrelation;
    f.validation = evaluate_run(spec, runs[h], f.values, options);
    f.validation.source = f.held_out;
    f.result = fit;
    folds.push_back(f);
  }
  return folds;
}

std::string format_identification(const IdentificationResult& r) {
  std::ostringstream os;
  os << fmt::format("thermal identification: {} parameter(s) from {} run(s), {} samples; {} start(s), best {} ({} iterations)\n",
                    r.params.size(), r.runs.size(), r.n, r.starts.size(), r.best_start + 1, r.starts[r.best_start].iterations);
  os << fmt::format("  {:<26} {:>9} {:>9} {:>9} {:>14} {:>7}  {}\n", "parameter", "start", "fitted", "SE", "SE (autocorr.)", "rel.",
                    "bounds");
  for (const auto& e : r.params)
    os << fmt::format("  {:<26} {:>9.4g} {:>9.4g} {:>9.3g} {:>14.3g} {:>6.1f}%  {:.3g} .. {:.3g}{}\n", short_name(e.name), e.start, e.value, e.se,
                      e.se_ac, 100.0 * e.relative_se_ac, e.lower, e.upper, e.on_bound ? " (ON BOUND)" : "");
  os << "  correlation:\n";
  for (std::size_t a = 0; a < r.params.size(); ++a) {
    os << fmt::format("    {:<26}", short_name(r.params[a].name));
    for (std::size_t b = 0; b < r.params.size(); ++b) os << fmt::format(" {:+.3f}", r.correlation[a][b]);
    os << "\n";
  }
  os << fmt::format("  collinearity index {:.2f} ({})\n", r.collinearity_index, r.collinearity_verdict);
  os << fmt::format("  residuals: std {:.3f} K, lag-1 autocorrelation {:.3f}, n_eff {:.0f} of {} (SE inflation x{:.2f})\n",
                    r.residual_std_C, r.lag1_autocorrelation, r.n_eff, r.n, r.se_inflation);
  for (const auto& d : r.runs)
    os << fmt::format("  fitted run {}: mean {:+.3f} K, std {:.3f} K, max |dev| {:.3f} K, RMS {:.3f} K (start {:.2f} degC)\n", d.source,
                      d.mean_C, d.std_C, d.max_abs_C, d.rms_C, d.start_temp_C);
  os << fmt::format("  {} simulations ({} with sensitivities), wall {:.1f} s\n", r.simulations, r.sensitivity_simulations, r.wall_s);
  if (r.starts.size() > 1) {
    os << "  starts:\n";
    for (std::size_t s = 0; s < r.starts.size(); ++s) {
      const auto& st = r.starts[s];
      std::vector<std::string> a, b;
      for (double v : st.start) a.push_back(fmt::format("{:.4g}", v));
      for (double v : st.final) b.push_back(fmt::format("{:.4g}", v));
      os << fmt::format("    {}: ({}) -> ({}), chi2 {:.2f}{}\n", s + 1, fmt::join(a, ", "), fmt::join(b, ", "), 2.0 * st.cost,
                        st.usable ? "" : " (not usable)");
    }
  }
  os << "  " << r.identifiability << "\n";
  for (const auto& w : r.warnings) os << "warning: " << w << "\n";
  return os.str();
}

std::string format_validation(const std::vector<ValidationFold>& folds, double sigma_C) {
  std::ostringstream os;
  os << fmt::format("leave-one-run-out validation ({} folds; noise level sigma = {:g} K):\n", folds.size(), sigma_C);
  for (const auto& f : folds) {
    std::vector<std::string> v;
    for (std::size_t j = 0; j < f.values.size(); ++j)
      v.push_back(fmt::format("{} {:.4g} +- {:.2g}", short_name(f.values[j].first), f.values[j].second, f.se_ac[j]));
    os << fmt::format("  held out {}:\n    fitted on the others: {} (collinearity {:.1f}); fit RMS {:.3f} K\n", f.held_out,
                      fmt::join(v, ", "), f.collinearity_index, f.fit.rms_C);
    os << fmt::format("    held-out deviation: mean {:+.3f} K, std {:.3f} K, max |dev| {:.3f} K, RMS {:.3f} K ({:.2f} sigma)\n",
                      f.validation.mean_C, f.validation.std_C, f.validation.max_abs_C, f.validation.rms_C, f.validation.rms_C / sigma_C);
  }
  return os.str();
}

}  // namespace edrive::thermal
