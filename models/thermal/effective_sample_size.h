// Effective number of independent samples of an autocorrelated residual series, for standard errors and
// information criteria on time series (diagnosis.md "Pitfalls": a temperature trace has far fewer independent
// samples than points). AR(1) approximation (Bayley & Hammersley, J. R. Stat. Soc. Suppl. 8, 1946; see also
// Zieba, Metrol. Meas. Syst. 17, 2010):
//   n_eff = n (1 - rho) / (1 + rho),  rho = lag-1 autocorrelation clamped to [0, 0.99],  n_eff >= 1
// A negative rho (alternating residuals) is taken as 0, so n_eff never exceeds n; the upper clamp keeps n_eff
// finite for a residual that is one smooth drift (rho -> 1). Standard errors scale by sqrt(n / n_eff).
#pragma once

#include <algorithm>

namespace edrive::thermal {

inline double clamped_lag1(double rho) { return std::clamp(rho, 0.0, 0.99); }

inline double effective_sample_size(double n, double rho) {
  const double r = clamped_lag1(rho);
  return std::max(1.0, n * (1.0 - r) / (1.0 + r));
}

}  // namespace edrive::thermal
