// The quality of a prediction in both conventions of the report (diagnosis.md step 1): chi^2 of the weighted
// residual with the 99 % band of its reduced value, and the reference study's deviation dP = (1 - P_model /
// P_meas) 100 % (MAPE, signed mean, max |dP|).
#pragma once

#include <Eigen/Dense>

#include "models/diagnose/effect_selection.h"

namespace edrive::diagnose {

// 1 + 2.33 sqrt(2 / dof): the one-sided 99 % limit of chi^2_red for a right model; +inf without degrees of freedom.
double chi2_band(int dof);

// pred_W predicted loss per point, p the number of fitted parameters.
FitQuality fit_quality(const Eigen::VectorXd& measured_W, const Eigen::VectorXd& pred_W, const Eigen::VectorXd& sigma_W, int p);

// (1 - P_pred / P_meas) 100 per point.
std::vector<double> deviation_pct(const Eigen::VectorXd& measured_W, const Eigen::VectorXd& pred_W);

}  // namespace edrive::diagnose
