// Spin versus load (diagnosis.md step 1): the weighted fit P_meas - P_model = c1 w + c2 w^2 + k |P_out| (w the
// output speed [rad/s]) with Birge-inflated standard errors, and which part's removal raises chi^2 more
// ("neither" when both rises stay below their 1 % chi^2 quantiles: 9.21 for the two spin terms, 6.63 for the
// load term). It tells whether the error sits in the intercept (spin losses) or the slope (load losses).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/effect_selection.h"

namespace edrive::diagnose {

// z = (P_meas - P_model) / sigma per point; not valid with 3 points or fewer or a singular fit.
SpinLoadSplit spin_load_split(const std::vector<Observation>& obs, const Eigen::VectorXd& sigma_W, const Eigen::VectorXd& z);

}  // namespace edrive::diagnose
