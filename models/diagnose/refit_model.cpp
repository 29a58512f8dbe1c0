#include "models/diagnose/refit_model.h"

#include "lib/error.h"

namespace edrive::diagnose {

bool RefitModel::evaluate(const std::vector<int>& effects, const std::vector<double>& betas, std::vector<double>& model_W,
                          Eigen::MatrixXd* J_W) const {
  try {
    if (!ctx_.in.model.evaluate(effects, betas, model_W, J_W)) return false;
  } catch (const Error&) {
    return false;
  }
  if (static_cast<Eigen::Index>(model_W.size()) != ctx_.n) return false;
  if (J_W != nullptr && (J_W->rows() != ctx_.n || J_W->cols() != static_cast<Eigen::Index>(effects.size()) || !J_W->allFinite())) return false;
  return true;
}

RefitProblem RefitModel::problem(const std::vector<int>& set, const std::vector<double>& start) const {
  RefitProblem rp;
  rp.measured_W = ctx_.y;
  rp.sigma_W = ctx_.sigma;
  for (int j : set) {
    rp.lower.push_back(ctx_.effect(j).beta_min);
    rp.upper.push_back(ctx_.effect(j).beta_max);
  }
  rp.start = start;
  if (nonlinear()) {
    rp.model = [this, set](const std::vector<double>& b, Eigen::VectorXd& mW, Eigen::MatrixXd* J) {
      std::vector<double> v;
      if (!evaluate(set, b, v, J)) return false;
      mW = Eigen::Map<const Eigen::VectorXd>(v.data(), ctx_.n);
      return true;
    };
    return rp;
  }
  Eigen::MatrixXd SQ(ctx_.n, static_cast<Eigen::Index>(set.size()));
  for (std::size_t c = 0; c < set.size(); ++c) SQ.col(static_cast<Eigen::Index>(c)) = ctx_.S.col(set[c]);
  rp.model = [SQ, &ctx = ctx_](const std::vector<double>& b, Eigen::VectorXd& mW, Eigen::MatrixXd* J) {
    mW = ctx.model + SQ * Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
    if (J != nullptr) *J = SQ;
    return true;
  };
  return rp;
}

}  // namespace edrive::diagnose
