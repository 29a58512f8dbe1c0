#include "models/diagnose/selection_context.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace edrive::diagnose {

namespace {

std::array<double, 3> region_features(const Observation& ob) {
  return {std::log(std::max(std::abs(ob.output_speed_rpm), 1e-9)), std::log(std::max(std::abs(ob.output_torque_Nm), 1e-9)), ob.oil_temp_C};
}

RegionOptions region_options(const Options& o) {
  RegionOptions ro;
  ro.max_depth = o.region_depth;
  ro.min_points = o.region_min_points;
  ro.permutations = o.region_permutations;
  ro.seed = o.seed;
  return ro;
}

CellFolds cell_folds_of(const Input& in) {
  std::vector<double> torque, speed;
  std::vector<int> mode;
  for (const auto& ob : in.obs) {
    torque.push_back(ob.output_torque_Nm);
    speed.push_back(ob.output_speed_rpm);
    mode.push_back(ob.mode);
  }
  return make_cell_folds(torque, speed, mode, in.options.folds, in.options.seed);
}

}  // namespace

SelectionContext::SelectionContext(const Input& input)
    : in(input), effects(input.effects), options(input.options), region(region_options(input.options)) {
  n = static_cast<Eigen::Index>(in.obs.size());
  m = static_cast<Eigen::Index>(in.effects.size());
  y.resize(n);
  model.resize(n);
  sigma.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Observation& ob = in.obs[static_cast<std::size_t>(i)];
    y(i) = ob.measured_W;
    model(i) = ob.model_W;
    sigma(i) = ob.sigma_W;
    region_x.push_back(region_features(ob));
  }
  z = (y - model).cwiseQuotient(sigma);
  S = in.signatures_W;
  A = sigma.cwiseInverse().asDiagonal() * S;
  lnN = std::log(static_cast<double>(n));
  for (Eigen::Index j = 0; j < m; ++j) {
    usable.push_back(A.col(j).squaredNorm() > 0.0);
    if (!usable.back())
      warnings.push_back(fmt::format("effect '{}' has no signature on these points (it cannot change the model here): not screened",
                                     effect(static_cast<int>(j)).id));
  }
  folds = cell_folds_of(in);
  if (folds.folds < 2) warnings.push_back("a single operating cell: no cross-validation is possible; CV errors are in-sample");
  grams = std::make_shared<const FoldGrams>(fold_grams(A, z, folds.fold_of_point, folds.folds));
  signatures = std::make_shared<const Eigen::MatrixXd>(S);
  linear_state({}, nominal);
}

Eigen::MatrixXd SelectionContext::weighted(const Eigen::MatrixXd& J_W) const { return sigma.cwiseInverse().asDiagonal() * J_W; }

bool SelectionContext::linear_state(const std::vector<int>& set, Linearisation& out) const {
  return linear_fit_state(model, grams, signatures, set, out);
}

}  // namespace edrive::diagnose
