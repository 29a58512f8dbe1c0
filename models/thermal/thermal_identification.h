// Identification of the thermal network (issue 6 item 3): fits the heat-transfer coefficients (and optionally
// the heat capacities) of the gearbox's thermal network to one or more measured bench runs by minimising the
// integrated squared oil-temperature error
//
//   minimise  sum_runs sum_i r_i^2,   r_i = (T_oil,sim(t_i; p) - T_oil,meas(t_i)) / sigma,   i = 1 .. N-1
//
// on each run's own sample grid (1 s for the bundled programme: the sum is the integral divided by the sample
// interval; t0 is left out, the simulation starts there). Bounded Levenberg-Marquardt (Ceres) in log-scaled
// parameters, the bounds by a smooth transform ln p = ln lo + (ln hi - ln lo) / (1 + e^-z) (every coefficient
// stays inside its box, the step is relative), multi-start from seeded log-uniform draws around the first start; the Jacobian dr/dp is exact: IDAS forward sensitivities of the oil
// temperature (ThermalBenchOptions::sensitivity_params), no finite differences.
//
// Uncertainty at the optimum:
//   cov = s^2 (J^T J)^-1,  s^2 = RSS / (n - k)                     (Gauss-Newton, white residuals)
//   rho = lag-1 autocorrelation of the residuals (within each run), n_eff = n (1 - rho) / (1 + rho)
//   SE_ac = SE sqrt(n / n_eff)                                     (AR(1) inflation: a temperature trace's
//                                                                    residuals are strongly correlated when
//                                                                    the model is not exact)
// plus the correlation matrix and the collinearity index (Brun, Reichert and Kuensch 2001) of the
// column-normalised sensitivity matrix, gamma = 1 / sqrt(lambda_min(S~^T S~)), with the verdicts of
// diagnosis.md: above 10 a warning, above 20 not identifiable.
//
// Validation: leave one run out (fit on the others, simulate the held-out run with the fitted parameters and
// report its mean / std / max / RMS deviation). docs/thermal-identification.md has the method and the results.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/warning_log.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_run.h"
#include "models/thermal/thermal_bench.h"

namespace edrive::thermal {

// One parameter to fit. `name` is a full parameter name (e.g. "thermal.oil_to_housing.alpha") or an unambiguous
// suffix of one of the network's fit parameters ("oil_to_housing.alpha"). Unset start: the data file's value;
// unset bounds: the data file's value / 10 .. x 10.
struct FitParameter {
  std::string name;
  std::optional<double> start, lower, upper;
};

// The bench options of a fit: the defaults with the tighter tolerances (rtol 1e-8, atol 1e-10).
inline ThermalBenchOptions fit_bench_options() {
  ThermalBenchOptions o;
  o.solver.rtol = 1e-8;
  o.solver.atol = 1e-10;
  return o;
}

struct IdentificationOptions {
  std::vector<FitParameter> params;  // empty: the three heat-transfer coefficients (fit_parameter_set "alpha")
  double sigma_C = 0.5;              // residual scale [K] (the measurement noise; the SEs do not depend on it)
  int starts = 1;                    // multi-start: 1 = the given start only
  unsigned seed = 1;                 // seed of the further starts
  double start_spread = 3.0;         // further starts: log-uniform within start / spread .. start x spread
  int max_iterations = 40;           // per start
  bool speculative_sensitivities = true;  // trial points with sensitivities (reused when the step is accepted)
  // Start temperature of every node of a run: explicit, else the intercept at t0 of a straight line through
  // the first `start_samples` measured samples (less noisy than the first sample alone).
  std::optional<double> start_temp_C;
  int start_samples = 30;
  double collinearity_warning = 10.0, collinearity_limit = 20.0;  // diagnosis.md
  double correlation_warning = 0.95;
  double relative_se_warning = 0.5;  // an SE_ac above half the value: the coefficient is not determined
  // Lag, constant ambient, solver tolerances (sensitivity_params are set here). The fit integrates tighter
  // than a plain run (rtol 1e-8 instead of 1e-6): at 1e-6 the step-size control makes the objective noisy by
  // ~0.3 chi2 units between neighbouring parameter values, which stalls the last LM steps.
  ThermalBenchOptions bench = fit_bench_options();
};

// "alpha": the three heat-transfer coefficients; "alpha+mass": plus the three heat capacities (steel.C,
// oil.V_fill, housing.C). Anything else: InputError.
std::vector<FitParameter> fit_parameter_set(const std::string& which);

// The full name of a fit parameter of `bench` (exact full name, or unique suffix of one of the network's
// alpha_params / capacity_params). Throws InputError "unknown parameter '<name>'" listing the valid names.
std::string resolve_fit_parameter(const ThermalBench& bench, const std::string& name);

struct ParameterEstimate {
  std::string name;             // full name
  double value = 0.0, start = 0.0, lower = 0.0, upper = 0.0;
  double se = 0.0;              // Gauss-Newton standard error (white residuals)
  double se_ac = 0.0;           // autocorrelation-aware: se * sqrt(n / n_eff)
  double relative_se_ac = 0.0;  // se_ac / value
  bool on_bound = false;
};

// Deviation of the simulated from the measured oil temperature on one run (samples 1 .. N-1) [K].
struct RunDeviation {
  std::string source;
  std::size_t samples = 0;
  double mean_C = 0.0, std_C = 0.0, max_abs_C = 0.0, rms_C = 0.0;
  double lag1_autocorrelation = 0.0;
  double start_temp_C = 0.0;  // the start temperature used
};

struct StartOutcome {
  std::vector<double> start, final;
  double cost = 0.0;  // 0.5 sum r^2 (Ceres' convention)
  int iterations = 0;
  bool usable = false;
  std::string report;
};

struct IdentificationResult {
  std::vector<ParameterEstimate> params;
  std::vector<std::vector<double>> correlation;
  double collinearity_index = 1.0;
  std::string collinearity_verdict;  // "ok", "warning" (> 10), "not identifiable" (> 20)
  std::string identifiability;       // a sentence on what the data determine
  std::size_t n = 0;                 // residuals (samples of all runs)
  double rss = 0.0;                  // sum r^2 (in units of sigma^2)
  double residual_std_C = 0.0;       // sqrt(RSS sigma^2 / (n - k))
  double lag1_autocorrelation = 0.0, n_eff = 0.0, se_inflation = 1.0;
  std::vector<RunDeviation> runs;    // per fitted run at the optimum
  std::vector<StartOutcome> starts;
  std::size_t best_start = 0;
  long simulations = 0, sensitivity_simulations = 0;
  double wall_s = 0.0;
  std::vector<std::string> warnings;
  // The models' validity warnings over all simulations of the fit (lib/warning_log.h).
  WarningLog model_warnings;
  std::vector<std::pair<std::string, double>> values() const;  // (full name, fitted value)
};

// The least-squares problem itself (the fit and the gradient test use it): one bench per run with the oil
// temperature sensitivities, one without (residual-only evaluations are ~5x cheaper).
class ThermalFitProblem {
 public:
  ThermalFitProblem(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs, const IdentificationOptions& options);
  ~ThermalFitProblem();
  ThermalFitProblem(const ThermalFitProblem&) = delete;
  ThermalFitProblem& operator=(const ThermalFitProblem&) = delete;

  std::size_t num_params() const { return names_.size(); }
  std::size_t num_residuals() const { return n_; }
  const std::vector<std::string>& names() const { return names_; }  // full names
  const std::vector<double>& start() const { return start_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  // Residuals r (size num_residuals()) at p (physical units); with J: dr/dp row-major (num_residuals x num_params).
  void evaluate(const std::vector<double>& p, std::vector<double>& r, std::vector<double>* J);
  // Objective F(p) = sum r^2 and, when asked, its gradient 2 J^T r from the sensitivities.
  double objective(const std::vector<double>& p, std::vector<double>* gradient = nullptr);
  // Per-run deviations at p [K] (residual-only simulations).
  std::vector<RunDeviation> deviations(const std::vector<double>& p);
  long simulations() const { return simulations_; }
  long sensitivity_simulations() const { return sensitivity_simulations_; }
  const IdentificationOptions& options() const { return options_; }
  // The warning logs of all bench models, merged (every simulated output time is an occasion).
  WarningLog warnings() const;

 private:
  struct RunBenches;
  IdentificationOptions options_;
  std::vector<std::string> names_;
  std::vector<double> start_, lower_, upper_;
  std::vector<std::unique_ptr<RunBenches>> benches_;
  std::size_t n_ = 0;
  long simulations_ = 0, sensitivity_simulations_ = 0;
  std::vector<double> cache_p_, cache_r_, cache_J_;
  bool cache_has_J_ = false;
};

// Fits the parameters to the runs (each must have oil_temp_C: else InputError naming the run).
IdentificationResult identify(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs,
                              const IdentificationOptions& options = {});

// Simulates `run` with the given parameter values (full names or suffixes) and compares its oil temperature.
RunDeviation evaluate_run(const gearbox::GearboxSpec& spec, const BenchRun& run,
                          const std::vector<std::pair<std::string, double>>& values, const IdentificationOptions& options = {});

struct ValidationFold {
  std::string held_out;
  std::vector<std::pair<std::string, double>> values;  // fitted on the other runs
  std::vector<double> se_ac;
  double collinearity_index = 0.0;
  RunDeviation fit;        // pooled deviation on the runs fitted
  RunDeviation validation; // the held-out run
  IdentificationResult result;  // the whole fit on the other runs
};

// Leave one run out: for each run (or only the runs with the indices `held_out`), fit on the others and
// validate on it (needs at least two runs).
std::vector<ValidationFold> leave_one_run_out(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs,
                                              const IdentificationOptions& options = {}, const std::vector<std::size_t>& held_out = {});

// Human-readable report (the CLI prints it).
std::string format_identification(const IdentificationResult& r);
std::string format_validation(const std::vector<ValidationFold>& folds, double sigma_C);

}  // namespace edrive::thermal
