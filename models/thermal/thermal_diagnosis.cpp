#include "models/thermal/thermal_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "lib/error.h"
#include "models/diagnose/catalogue.h"
#include "models/diagnose/gearbox_diagnosis.h"
#include "models/thermal/effective_sample_size.h"

namespace edrive::thermal {

const diagnose::EffectInfo& time_series_effect(const std::string& id) { return diagnose::catalogue_entry(id); }

std::vector<std::string> default_time_series_effects(const Model& model) {
  std::vector<std::string> ids;
  for (const EffectDeclaration* e : model.parameters().effects())
    if (e->time_series_candidate) ids.push_back(e->id);
  return ids;
}

double TimeSeriesReport::cos_between(const std::string& a, const std::string& b) const {
  auto pos = [&](const std::string& id) {
    for (std::size_t k = 0; k < screening_ids.size(); ++k)
      if (screening_ids[k] == id) return k;
    throw InputError(fmt::format("effect '{}' was not screened", id));
  };
  return signature_cos[pos(a)][pos(b)];
}

namespace {

// One run evaluated at given effect betas and heat-transfer coefficients: whitened residual and signatures on
// the subsampled grid.
struct RunData {
  Eigen::VectorXd r;  // (T_meas - T_model) / sigma
  Eigen::MatrixXd S;  // d T_oil / d beta_j / sigma, one column per requested effect
  Eigen::MatrixXd A;  // d T_oil / d ln(alpha_k) / sigma, one column per heat-transfer coefficient (if requested)
};

struct Evaluator {
  const gearbox::GearboxSpec& spec;
  const std::vector<BenchRun>& runs;
  const TimeSeriesOptions& o;

  RunData run(std::size_t k, const std::vector<std::string>& ids, const std::vector<double>& betas,
              const std::vector<std::string>& sig_ids, const std::vector<double>* alphas, bool want_alpha) const {
    ThermalBenchOptions bo = o.bench;
    bo.output_interval_s = 0.0;
    bo.energy_meters = false;
    bo.sensitivity_error_control = false;
    // Build once to learn the parameter names, then again with the sensitivity list (the list is fixed at
    // construction of the solver inside simulate()).
    ThermalBench probe(spec, runs[k], bo);
    std::vector<std::vector<std::string>> sig_params;
    std::vector<std::string> all;
    for (const auto& id : sig_ids) {
      std::vector<std::string> names;
      for (int p : probe.model().parameters().effect_sites(id)) names.push_back(probe.model().parameters().info(p).name);
      if (names.empty()) throw InputError(fmt::format("effect '{}': no component of this gearbox or its thermal network carries it", id));
      sig_params.push_back(names);
      all.insert(all.end(), names.begin(), names.end());
    }
    const auto& alpha_params = probe.nodes().alpha_params;
    if (want_alpha) all.insert(all.end(), alpha_params.begin(), alpha_params.end());
    bo.sensitivity_params = all;
    ThermalBench bench(spec, runs[k], bo);
    for (std::size_t j = 0; j < ids.size(); ++j)
      for (int p : bench.model().parameters().effect_sites(ids[j])) bench.model().parameters().set(p, betas[j]);
    if (alphas)
      for (std::size_t a = 0; a < alpha_params.size(); ++a) bench.set_parameter(alpha_params[a], (*alphas)[a]);
    const ThermalRunResult res = bench.simulate();
    // Subsample.
    std::vector<std::size_t> idx;
    double next = runs[k].time_s.front();
    for (std::size_t i = 0; i < res.time_s.size(); ++i)
      if (res.time_s[i] >= next - 1e-9) {
        idx.push_back(i);
        next = res.time_s[i] + o.subsample_s;
      }
    const auto& T = res.temperature("oil");
    RunData d;
    const long n = static_cast<long>(idx.size());
    d.r.resize(n);
    d.S.setZero(n, static_cast<long>(sig_ids.size()));
    d.A.setZero(n, want_alpha ? static_cast<long>(alpha_params.size()) : 0);
    for (long i = 0; i < n; ++i) {
      const std::size_t s = idx[static_cast<std::size_t>(i)];
      d.r(i) = (runs[k].oil_temp_C[s] - T[s]) / o.sigma_K;
      std::size_t row = 0;
      for (std::size_t j = 0; j < sig_ids.size(); ++j)
        for (std::size_t q = 0; q < sig_params[j].size(); ++q) d.S(i, static_cast<long>(j)) += res.oil_temp_sensitivity[row++][s] / o.sigma_K;
      if (want_alpha)
        for (std::size_t a = 0; a < alpha_params.size(); ++a)
          d.A(i, static_cast<long>(a)) = res.oil_temp_sensitivity[row + a][s] * bench.parameter(alpha_params[a]) / o.sigma_K;
    }
    return d;
  }
};

// Stacked data of a subset of runs and columns.
struct Stack {
  Eigen::VectorXd r;
  Eigen::MatrixXd X;
  std::vector<long> run_start;  // row where each stacked run starts
};

Stack stack(const std::vector<RunData>& data, const std::vector<int>& cols, const std::vector<std::size_t>& which, bool alpha = false) {
  long n = 0;
  for (auto k : which) n += data[k].r.size();
  Stack s;
  s.r.resize(n);
  s.X.setZero(n, static_cast<long>(cols.size()));
  long row = 0;
  for (auto k : which) {
    s.run_start.push_back(row);
    const long m = data[k].r.size();
    s.r.segment(row, m) = data[k].r;
    for (std::size_t c = 0; c < cols.size(); ++c) s.X.block(row, static_cast<long>(c), m, 1) = (alpha ? data[k].A : data[k].S).col(cols[c]);
    row += m;
  }
  return s;
}

Eigen::VectorXd lstsq(const Eigen::MatrixXd& X, const Eigen::VectorXd& r) {
  if (X.cols() == 0) return Eigen::VectorXd();
  return X.colPivHouseholderQr().solve(r);
}

// Lag-1 autocorrelation of a residual, pooled over the runs (no products across run boundaries).
double lag1(const Eigen::VectorXd& e, const std::vector<long>& starts) {
  double num = 0.0, den = e.squaredNorm();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const long a = starts[k], b = k + 1 < starts.size() ? starts[k + 1] : e.size();
    for (long i = a + 1; i < b; ++i) num += e(i) * e(i - 1);
  }
  return den > 0.0 ? clamped_lag1(num / den) : 0.0;
}

struct LinearFit {
  Eigen::VectorXd beta, se;
  double chi2 = 0.0, rho1 = 0.0, n_eff = 0.0;
  long n = 0;
};

LinearFit fit(const std::vector<RunData>& data, const std::vector<int>& cols, const std::vector<std::size_t>& which) {
  const Stack s = stack(data, cols, which);
  LinearFit f;
  f.n = s.r.size();
  f.beta = lstsq(s.X, s.r);
  const Eigen::VectorXd e = cols.empty() ? s.r : Eigen::VectorXd(s.r - s.X * f.beta);
  f.chi2 = e.squaredNorm();
  f.rho1 = lag1(e, s.run_start);
  f.n_eff = effective_sample_size(static_cast<double>(f.n), f.rho1);
  if (!cols.empty()) {
    const Eigen::MatrixXd cov = (s.X.transpose() * s.X).completeOrthogonalDecomposition().pseudoInverse();
    const double dof = std::max(1.0, static_cast<double>(f.n) - static_cast<double>(cols.size()));
    const double scale = std::max(1.0, f.chi2 / dof) * static_cast<double>(f.n) / f.n_eff;
    f.se = (cov.diagonal() * scale).cwiseSqrt();
  }
  return f;
}

// Cross-validated RMS [in sigma units]: leave one run out, or with one run its two halves in time.
double cv_rms(const std::vector<RunData>& data, const std::vector<int>& cols) {
  double sse = 0.0;
  long n = 0;
  if (data.size() >= 2) {
    for (std::size_t k = 0; k < data.size(); ++k) {
      std::vector<std::size_t> train;
      for (std::size_t q = 0; q < data.size(); ++q)
        if (q != k) train.push_back(q);
      const LinearFit f = fit(data, cols, train);
      const Stack t = stack(data, cols, {k});
      const Eigen::VectorXd e = cols.empty() ? t.r : Eigen::VectorXd(t.r - t.X * f.beta);
      sse += e.squaredNorm();
      n += e.size();
    }
  } else {
    const RunData& d = data.front();
    const long m = d.r.size(), h = m / 2;
    for (int half = 0; half < 2; ++half) {
      const long a = half == 0 ? 0 : h, b = half == 0 ? h : m;  // predict [a, b) from the other half
      const long ta = half == 0 ? h : 0, tb = half == 0 ? m : h;
      Eigen::VectorXd beta;
      if (!cols.empty()) {
        Eigen::MatrixXd X(tb - ta, static_cast<long>(cols.size()));
        for (std::size_t c = 0; c < cols.size(); ++c) X.col(static_cast<long>(c)) = d.S.col(cols[c]).segment(ta, tb - ta);
        beta = lstsq(X, d.r.segment(ta, tb - ta));
      }
      for (long i = a; i < b; ++i) {
        double e = d.r(i);
        for (std::size_t c = 0; c < cols.size(); ++c) e -= d.S(i, cols[c]) * beta(static_cast<long>(c));
        sse += e * e;
        ++n;
      }
    }
  }
  return std::sqrt(sse / static_cast<double>(std::max<long>(1, n)));
}

std::vector<std::size_t> all_runs(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = k;
  return v;
}

// Screening, one effect at a time, ranked by cross-validated RMS.
void screen(const std::vector<RunData>& data, const TimeSeriesOptions& o, const LinearFit& f0, const std::vector<std::size_t>& every,
            TimeSeriesReport& rep) {
  const int m = static_cast<int>(o.effects.size());
  rep.screening_ids = o.effects;
  for (int j = 0; j < m; ++j) {
    TimeSeriesScreen sc;
    sc.id = o.effects[static_cast<std::size_t>(j)];
    const LinearFit f = fit(data, {j}, every);
    sc.beta = f.beta(0);
    sc.se = f.se(0);
    sc.rho1 = f.rho1;
    sc.n_eff = f.n_eff;
    sc.rms_K = std::sqrt(f.chi2 / static_cast<double>(f.n)) * o.sigma_K;
    sc.cv_rms_K = cv_rms(data, {j}) * o.sigma_K;
    sc.explained_share = f0.chi2 > 0.0 ? 1.0 - f.chi2 / f0.chi2 : 0.0;
    sc.delta_bic = (f.chi2 - f0.chi2) * f.n_eff / static_cast<double>(f.n) + std::log(f.n_eff);
    sc.plausible = diagnose::plausible(time_series_effect(sc.id), sc.beta);
    rep.screening.push_back(sc);
  }
  std::sort(rep.screening.begin(), rep.screening.end(), [](const auto& a, const auto& b) { return a.cv_rms_K < b.cv_rms_K; });
  for (std::size_t k = 0; k < rep.screening.size(); ++k) rep.screening[k].rank = static_cast<int>(k) + 1;

}

// Signature cosines between the screened effects and the groups alike beyond o.confound_cos.
void group_confounded(const std::vector<RunData>& data, const TimeSeriesOptions& o, const std::vector<std::size_t>& every,
                      TimeSeriesReport& rep) {
  const int m = static_cast<int>(o.effects.size());
  const Stack s = stack(data, [&] { std::vector<int> c(static_cast<std::size_t>(m)); for (int j = 0; j < m; ++j) c[static_cast<std::size_t>(j)] = j; return c; }(), every);
  rep.signature_cos.assign(static_cast<std::size_t>(m), std::vector<double>(static_cast<std::size_t>(m), 0.0));
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const double na = s.X.col(a).norm(), nb = s.X.col(b).norm();
      rep.signature_cos[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = na > 0 && nb > 0 ? s.X.col(a).dot(s.X.col(b)) / (na * nb) : 0.0;
    }
  std::vector<bool> used(static_cast<std::size_t>(m), false);
  for (int a = 0; a < m; ++a) {
    if (used[static_cast<std::size_t>(a)]) continue;
    std::vector<std::string> g = {o.effects[static_cast<std::size_t>(a)]};
    for (int b = a + 1; b < m; ++b)
      if (!used[static_cast<std::size_t>(b)] && std::abs(rep.signature_cos[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]) > o.confound_cos) {
        g.push_back(o.effects[static_cast<std::size_t>(b)]);
        used[static_cast<std::size_t>(b)] = true;
      }
    if (g.size() > 1) rep.confounded_groups.push_back(g);
  }
}

// The forward selection's outcome: the selected candidates (indices into o.effects), what was accepted, and the
// cross-validated RMS (in sigma) and fit of the last accepted set.
struct Selection {
  std::vector<int> sel;
  std::vector<TimeSeriesAccepted> acc;
  double cv_cur = 0.0;
  LinearFit f_cur;
};

// Forward selection with the gates (CV gain, delta-BIC, plausible beta).
Selection select_forward(const std::vector<RunData>& data, const TimeSeriesOptions& o, const LinearFit& f0, double cv_before_K,
                         const std::vector<std::size_t>& every) {
  const int m = static_cast<int>(o.effects.size());
  Selection out;
  std::vector<int>& sel = out.sel;
  std::vector<TimeSeriesAccepted>& acc = out.acc;
  double& cv_cur = out.cv_cur;
  LinearFit& f_cur = out.f_cur;
  cv_cur = cv_before_K / o.sigma_K;
  f_cur = f0;
  while (static_cast<int>(sel.size()) < o.max_effects) {
    int best = -1;
    double best_cv = 1e300;
    for (int j = 0; j < m; ++j) {
      if (std::find(sel.begin(), sel.end(), j) != sel.end()) continue;
      std::vector<int> c = sel;
      c.push_back(j);
      const double cv = cv_rms(data, c);
      if (cv < best_cv) {
        best_cv = cv;
        best = j;
      }
    }
    if (best < 0) break;
    std::vector<int> c = sel;
    c.push_back(best);
    const LinearFit f = fit(data, c, every);
    const double gain = 1.0 - best_cv / cv_cur;
    const double dbic = (f.chi2 - f_cur.chi2) * f.n_eff / static_cast<double>(f.n) + std::log(f.n_eff);
    const bool plaus = diagnose::plausible(time_series_effect(o.effects[static_cast<std::size_t>(best)]), f.beta(static_cast<long>(c.size()) - 1));
    if (gain < o.min_cv_gain || dbic > o.max_delta_bic || !plaus) break;
    TimeSeriesAccepted a;
    a.id = o.effects[static_cast<std::size_t>(best)];
    a.beta = f.beta(static_cast<long>(c.size()) - 1);
    a.se = f.se(static_cast<long>(c.size()) - 1);
    a.cv_rms_before_K = cv_cur * o.sigma_K;
    a.cv_rms_after_K = best_cv * o.sigma_K;
    a.delta_bic = dbic;
    acc.push_back(a);
    sel = c;
    cv_cur = best_cv;
    f_cur = f;
  }

  return out;
}

// Nonlinear refit of the selected set through the model (Gauss-Newton with re-simulated sensitivities).
void refit_selected(const Evaluator& ev, std::size_t num_runs, const TimeSeriesOptions& o, const std::vector<std::size_t>& every,
                    Selection& s, TimeSeriesReport& rep) {
  const auto& sel = s.sel;
  auto& acc = s.acc;
  rep.rms_after_K = rep.rms_before_K;
  rep.cv_rms_after_K = s.cv_cur * o.sigma_K;
  if (!sel.empty()) {
    std::vector<std::string> ids;
    std::vector<double> betas;
    for (const auto& a : acc) {
      ids.push_back(a.id);
      betas.push_back(a.beta);
    }
    LinearFit fl;
    for (int it = 0; it < o.refit_iterations; ++it) {
      std::vector<RunData> d;
      for (std::size_t k = 0; k < num_runs; ++k) d.push_back(ev.run(k, ids, betas, ids, nullptr, false));
      std::vector<int> cols(ids.size());
      for (std::size_t q = 0; q < ids.size(); ++q) cols[q] = static_cast<int>(q);
      fl = fit(d, cols, every);
      double step = 0.0;
      for (std::size_t q = 0; q < ids.size(); ++q) {
        const auto& info = time_series_effect(ids[q]);
        const double nb = std::clamp(betas[q] + fl.beta(static_cast<long>(q)), info.beta_min, info.beta_max);
        step = std::max(step, std::abs(nb - betas[q]) / std::max(fl.se(static_cast<long>(q)), 1e-12));
        betas[q] = nb;
      }
      rep.rms_after_K = std::sqrt(fit(d, {}, every).chi2 / static_cast<double>(fl.n)) * o.sigma_K;
      if (step < 0.01) break;
    }
    for (std::size_t q = 0; q < acc.size(); ++q) {
      acc[q].beta = betas[q];
      acc[q].se = fl.se(static_cast<long>(q));
    }
  }
}

// The alternative explanation: the three heat-transfer coefficients refitted alone (Gauss-Newton in ln alpha).
HeatTransferRefit refit_heat_transfer_only(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs, const Evaluator& ev,
                                           const TimeSeriesOptions& o, const LinearFit& f0, double rms_before_K,
                                           const std::vector<std::size_t>& every) {
  ThermalBench probe(spec, runs.front(), o.bench);
  HeatTransferRefit h;
  h.params = probe.nodes().alpha_params;
  for (const auto& p : h.params) h.nominal.push_back(probe.parameter(p));
  std::vector<double> alpha = h.nominal;
  double rms = rms_before_K;
  double rho = f0.rho1;
  long n = f0.n;
  for (int it = 0; it < 6; ++it) {
    std::vector<RunData> d;
    for (std::size_t k = 0; k < runs.size(); ++k) d.push_back(ev.run(k, {}, {}, {}, &alpha, true));
    const Stack s = stack(d, {0, 1, 2}, every, true);
    rms = std::sqrt(s.r.squaredNorm() / static_cast<double>(s.r.size())) * o.sigma_K;
    rho = lag1(s.r, s.run_start);
    n = s.r.size();
    const Eigen::VectorXd dx = lstsq(s.X, s.r);
    double mx = 0.0;
    for (std::size_t a = 0; a < alpha.size(); ++a) {
      // Bounded: a factor 5 either way of the data file's value (beyond it the coefficient is not a
      // heat-transfer coefficient of this box any more, and the oil trace alone cannot bound it).
      const double lo = std::log(h.nominal[a] / 5.0), hi = std::log(h.nominal[a] * 5.0);
      const double x = std::clamp(std::log(alpha[a]) + std::clamp(dx(static_cast<long>(a)), -1.0, 1.0), lo, hi);
      mx = std::max(mx, std::abs(x - std::log(alpha[a])));
      alpha[a] = std::exp(x);
    }
    if (mx < 1e-4) break;
  }
  std::vector<RunData> d;
  for (std::size_t k = 0; k < runs.size(); ++k) d.push_back(ev.run(k, {}, {}, {}, &alpha, false));
  const LinearFit fa = fit(d, {}, every);
  rms = std::sqrt(fa.chi2 / static_cast<double>(fa.n)) * o.sigma_K;
  rho = fa.rho1;
  n = fa.n;
  h.fitted = alpha;
  h.rms_K = rms;
  const double n_eff = effective_sample_size(static_cast<double>(n), rho);
  h.reaches_noise_floor = rms <= o.sigma_K * std::sqrt(1.0 + 2.33 * std::sqrt(2.0 / n_eff));
  return h;
}

// The report's text.
std::string report_text(const TimeSeriesReport& rep, const TimeSeriesOptions& o, const LinearFit& f0, std::size_t num_runs) {
  std::string t;
  t += fmt::format("diagnosis on {} temperature run(s), {} samples (every {:.0f} s), sigma {:.2f} K\n", rep.runs, rep.samples,
                   o.subsample_s, o.sigma_K);
  t += fmt::format("where it fails: oil temperature RMS {:.2f} K (mean {:+.2f} K), lag-1 autocorrelation {:.2f} "
                   "(effective samples {:.0f} of {}), cross-validated RMS {:.2f} K ({})\n",
                   rep.rms_before_K, rep.mean_before_K, rep.rho1_before, f0.n_eff, f0.n, rep.cv_rms_before_K,
                   num_runs >= 2 ? "leave one run out" : "the run's two halves");
  t += "screening (one effect at a time; SE autocorrelation-aware):\n";
  t += fmt::format("  {:>4} {:<22} {:>10} {:>9} {:>8} {:>9} {:>9} {:>9}  {}\n", "rank", "effect", "beta", "SE", "RMS K",
                   "CV RMS K", "explained", "dBIC", "plausible");
  for (const auto& sc : rep.screening)
    t += fmt::format("  {:>4} {:<22} {:>10.4g} {:>9.3g} {:>8.3f} {:>9.3f} {:>8.1f}% {:>9.1f}  {}\n", sc.rank, sc.id, sc.beta, sc.se,
                     sc.rms_K, sc.cv_rms_K, 100.0 * sc.explained_share, sc.delta_bic, sc.plausible ? "yes" : "no");
  if (rep.accepted.empty()) t += "accepted: none (no candidate passes the gates: CV gain >= 10 %, dBIC <= -6, plausible)\n";
  for (const auto& a : rep.accepted)
    t += fmt::format("accepted: {} beta = {:.4g} +- {:.3g} (CV RMS {:.3f} -> {:.3f} K, dBIC {:.1f})\n", a.id, a.beta, a.se,
                     a.cv_rms_before_K, a.cv_rms_after_K, a.delta_bic);
  t += fmt::format("after: RMS {:.2f} K (noise band {:.2f} K){}\n", rep.rms_after_K, rep.noise_floor_rms_K,
                   rep.unexplained ? ": no catalogued effect explains the remaining deviation" : "");
  for (const auto& g : rep.confounded_groups) {
    std::string s;
    for (const auto& id : g) s += (s.empty() ? "" : ", ") + id;
    t += fmt::format("confounded on these runs (|cos| > {}): {{{}}}: their sum is determined, the split is not\n", o.confound_cos, s);
  }
  const auto& h = rep.heat_transfer_only;
  t += "heat-transfer coefficients refitted alone (the alternative explanation):";
  for (std::size_t a = 0; a < h.params.size(); ++a) t += fmt::format(" {:.0f} -> {:.0f}", h.nominal[a], h.fitted[a]);
  t += fmt::format(" W/(m2 K); RMS {:.2f} K: {}\n", h.rms_K, h.reaches_noise_floor ? "reaches the noise floor" : "does not reach the noise floor");
  return t;
}

}  // namespace

TimeSeriesReport diagnose_runs(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs, const TimeSeriesOptions& options) {
  if (runs.empty()) throw InputError("diagnose --runs: no temperature run given");
  for (const auto& run : runs)
    if (!run.has_measured_oil())
      throw InputError(fmt::format("{}: no measured oil temperature (column 'oil_temp_C'): nothing to diagnose", run.source));
  if (!(options.sigma_K > 0.0)) throw InputError(fmt::format("diagnose --runs: sigma must be > 0 K (got {})", options.sigma_K));
  TimeSeriesOptions o = options;
  if (o.effects.empty()) o.effects = default_time_series_effects(ThermalBench(spec, runs.front(), o.bench).model());
  if (o.effects.empty()) throw InputError("diagnose --runs: the model carries no candidate effect");
  for (const auto& id : o.effects) (void)time_series_effect(id);
  const Evaluator ev{spec, runs, o};
  const std::vector<std::size_t> every = all_runs(runs.size());

  // Nominal model: residuals and the signatures of every candidate.
  std::vector<RunData> data;
  for (std::size_t k = 0; k < runs.size(); ++k) data.push_back(ev.run(k, {}, {}, o.effects, nullptr, false));
  TimeSeriesReport rep;
  rep.runs = static_cast<int>(runs.size());
  rep.sigma_K = o.sigma_K;
  const LinearFit f0 = fit(data, {}, every);
  rep.samples = static_cast<int>(f0.n);
  rep.rms_before_K = std::sqrt(f0.chi2 / static_cast<double>(f0.n)) * o.sigma_K;
  {
    const Stack s = stack(data, {}, every);
    rep.mean_before_K = s.r.mean() * o.sigma_K;
  }
  rep.rho1_before = f0.rho1;
  rep.cv_rms_before_K = cv_rms(data, {}) * o.sigma_K;

  screen(data, o, f0, every, rep);
  group_confounded(data, o, every, rep);
  Selection s = select_forward(data, o, f0, rep.cv_rms_before_K, every);
  refit_selected(ev, runs.size(), o, every, s, rep);
  rep.accepted = s.acc;
  rep.heat_transfer_only = refit_heat_transfer_only(spec, runs, ev, o, f0, rep.rms_before_K, every);
  // Unexplained: still outside the noise band after the selection.
  {
    const double band = o.sigma_K * std::sqrt(1.0 + 2.33 * std::sqrt(2.0 / std::max(1.0, s.f_cur.n_eff)));
    rep.noise_floor_rms_K = band;
    rep.unexplained = rep.rms_after_K > band;
  }

  rep.text = report_text(rep, o, f0, runs.size());
  return rep;
}

}  // namespace edrive::thermal
