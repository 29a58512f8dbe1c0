// `edrive diagnose --runs`: the diagnosis on bench temperature runs (issue 6, item 4; diagnosis.md). The
// observable is the oil temperature trace; an effect's signature is d T_oil(t) / d beta from IDAS forward
// sensitivities of the coupled gearbox + thermal model (the residual reads beta from the model's parameter
// vector). Loss effects (the map catalogue) and thermal effects (convection growing with splash, housing
// radiation, extra thermal mass) are screened side by side, so a wrong loss law shows up as a loss effect instead
// of being absorbed into heat-transfer coefficients; a refit of the heat-transfer coefficients alone is reported
// as the alternative explanation.
//
// Statistics (diagnosis.md "Pitfalls": time series have far fewer independent samples than points):
//   - residuals r = (T_meas - T_model) / sigma on a subsampled grid (default every 10 s);
//   - standard errors inflated for autocorrelation: lag-1 autocorrelation rho of the fitted residual, effective
//     sample size n_eff = n (1 - rho) / (1 + rho), SE x sqrt(n / n_eff); delta-BIC on the effective chi^2;
//   - validation by run (leave one run out); with a single run, by its halves in time;
//   - forward selection with the gates of diagnosis.md (CV gain >= 10 %, delta-BIC <= -6, plausible beta), then a
//     nonlinear refit of the selected set through the model (Gauss-Newton with re-simulated sensitivities).
#pragma once

#include <string>
#include <vector>

#include "models/diagnose/effect_info.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/bench_run.h"
#include "models/thermal/thermal_bench.h"

namespace edrive::thermal {

// Catalogue entry of a loss or thermal effect id; throws InputError listing the known ids.
const diagnose::EffectInfo& time_series_effect(const std::string& id);
// The default candidates on temperature runs: the effects of the thermal bench model declared as time-series
// candidates (the loss effects that change the heat input and the thermal effects), in model order.
std::vector<std::string> default_time_series_effects(const Model& thermal_bench_model);

struct TimeSeriesOptions {
  double sigma_K = 0.5;           // noise of the measured oil temperature (one standard deviation)
  double subsample_s = 10.0;      // residual grid
  std::vector<std::string> effects;  // empty: default_time_series_effects() of the run's model
  int max_effects = 2;
  double min_cv_gain = 0.10;
  double max_delta_bic = -6.0;
  double confound_cos = 0.98;
  int refit_iterations = 4;
  ThermalBenchOptions bench;      // lag, ambient, solver (the sensitivity parameters are set by the diagnosis)
};

struct TimeSeriesScreen {
  std::string id;
  int rank = 0;
  double beta = 0.0, se = 0.0;  // se: autocorrelation-aware
  double rho1 = 0.0, n_eff = 0.0;
  double rms_K = 0.0, cv_rms_K = 0.0, explained_share = 0.0, delta_bic = 0.0;
  bool plausible = false;
};

struct TimeSeriesAccepted {
  std::string id;
  double beta = 0.0, se = 0.0;  // after the nonlinear refit
  double cv_rms_before_K = 0.0, cv_rms_after_K = 0.0, delta_bic = 0.0;
};

struct HeatTransferRefit {
  std::vector<std::string> params;
  std::vector<double> nominal, fitted;
  double rms_K = 0.0;
  bool reaches_noise_floor = false;
};

struct TimeSeriesReport {
  int runs = 0, samples = 0;
  double sigma_K = 0.0, noise_floor_rms_K = 0.0;  // noise_floor_rms_K: the RMS a right model reaches (= sigma) with its band
  double rms_before_K = 0.0, mean_before_K = 0.0, cv_rms_before_K = 0.0;
  double rms_after_K = 0.0, cv_rms_after_K = 0.0;
  double rho1_before = 0.0;
  std::vector<TimeSeriesScreen> screening;  // ranked by cross-validated RMS
  std::vector<TimeSeriesAccepted> accepted;
  std::vector<std::vector<std::string>> confounded_groups;
  std::vector<std::vector<double>> signature_cos;  // between the screened effects (order of `screening_ids`)
  std::vector<std::string> screening_ids;
  HeatTransferRefit heat_transfer_only;
  bool unexplained = false;
  std::string text;
  double cos_between(const std::string& a, const std::string& b) const;
};

// Runs the diagnosis; every run must have a measured oil temperature (InputError naming the run otherwise).
TimeSeriesReport diagnose_runs(const gearbox::GearboxSpec& spec, const std::vector<BenchRun>& runs,
                               const TimeSeriesOptions& options = {});

}  // namespace edrive::thermal
