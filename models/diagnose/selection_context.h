// What every stage of the diagnosis reads (diagnosis.md "What goes in"): the input, its weighted linear view
// (weighted_fit.h), the cross-validation folds by operating cell, the region features, the nominal Gram
// matrices and the nominal state of the selection. Built once from a validated input; the stages never
// change it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/cell_folds.h"
#include "models/diagnose/effect_selection.h"
#include "models/diagnose/linearisation.h"
#include "models/diagnose/region_tree.h"
#include "models/diagnose/weighted_fit.h"

namespace edrive::diagnose {

struct SelectionContext {
  explicit SelectionContext(const Input& input);  // input must outlive the context

  const Input& in;
  const std::vector<EffectInfo>& effects;
  const Options& options;
  Eigen::Index n = 0, m = 0;           // points, effects
  Eigen::VectorXd y, model, sigma, z;  // measured, nominal model and sigma [W]; z = (y - model) / sigma
  Eigen::MatrixXd S, A;                // signatures [W per unit beta] and the weighted A = S / sigma
  std::vector<bool> usable;            // effect j has a signature on these points
  CellFolds folds;
  double lnN = 0.0;
  std::vector<std::array<double, 3>> region_x;  // per point: ln n, ln |T|, oil temperature
  RegionOptions region;
  std::shared_ptr<const FoldGrams> grams;            // of A and z (the nominal problem)
  std::shared_ptr<const Eigen::MatrixXd> signatures;  // S, shared with the linear path's states
  Linearisation nominal;                             // every beta 0
  std::vector<std::string> warnings;                 // effects without a signature, no cross-validation

  const std::vector<int>& fold_of_point() const { return folds.fold_of_point; }
  int fold_count() const { return folds.folds; }
  const EffectInfo& effect(int j) const { return effects[static_cast<std::size_t>(j)]; }
  // The weighted local signatures of a linearisation's Jacobian [W]: sigma^-1 J.
  Eigen::MatrixXd weighted(const Eigen::MatrixXd& J_W) const;
  // The linear path's state of a set on the nominal problem.
  bool linear_state(const std::vector<int>& set, Linearisation& out) const;
};

}  // namespace edrive::diagnose
