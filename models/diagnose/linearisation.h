// A linearisation of the model around the betas of a selected set (diagnosis.md step 3): the weighted local
// signatures and residual as fold Gram matrices g, the betas `offset` at which they were taken, and the model
// there. A trial fit of the set Q estimates beta_Q - offset_Q on g.
//   Linear path: one linearisation at beta = 0 for every step (offset 0, trial betas absolute), so the
//   bootstrap reruns reuse one set of Gram matrices.
//   Gauss-Newton path (Input::model): every accepted step is refit with bounds and re-linearised at the refit
//   betas (gauss_newton_stepwise.h), so a nonlinear law is not helped along by spurious extra effects.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/weighted_fit.h"

namespace edrive::diagnose {

struct Linearisation {
  std::vector<int> sel;
  std::vector<double> beta;    // of sel, absolute
  std::vector<double> offset;  // of sel, where g was built
  std::shared_ptr<const FoldGrams> g;
  std::shared_ptr<const Eigen::MatrixXd> J_W;  // local signatures [W], n x m, at offset
  double chi2 = 0.0;                           // at beta
  double cv = 0.0;                             // cv_error(g, sel)
  Eigen::VectorXd base_W;                      // model at offset
  Eigen::VectorXd pred_W;                      // model at beta
};

// Absolute betas of Q from increments delta on lin (an effect outside lin.sel has offset 0).
std::vector<double> absolute_betas(const Linearisation& lin, const std::vector<int>& Q, const Eigen::VectorXd& delta);

// Mean |dP| [%] of the held-out predictions of the set `cols` on lin (each point predicted by its fold's fit);
// NaN when a training fit is singular.
double cv_mape_pct(const Linearisation& lin, const std::vector<int>& cols, const Eigen::VectorXd& measured_W,
                   const std::vector<int>& fold_of_point);

// The linear path's linearisation of a set: its weighted least-squares fit on the Gram matrices g of the
// signatures S_W around the model base_W. False when the set's signatures are linearly dependent.
bool linear_fit_state(const Eigen::VectorXd& base_W, std::shared_ptr<const FoldGrams> g, std::shared_ptr<const Eigen::MatrixXd> S_W,
                      const std::vector<int>& set, Linearisation& out);

}  // namespace edrive::diagnose
