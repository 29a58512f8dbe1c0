#include "solver/sensitivity_residual_cache.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace edrive {

SensitivityResidualCache::SensitivityResidualCache(const Model& model, Workspace& ws, std::vector<int> params)
    : model_(&model), ws_(&ws), params_(std::move(params)), n_(static_cast<std::size_t>(model.size())) {
  const auto nnz = static_cast<std::size_t>(model.jacobian_pattern().nnz());
  Fy_.assign(nnz, 0.0);
  Fyp_.assign(nnz, 0.0);
  Fp_.assign(params_.size() * n_, 0.0);
}

bool SensitivityResidualCache::cached_at(double t, const double* y, const double* yp) const {
  return valid_ && t == t_ && std::equal(y, y + n_, y_.begin()) && std::equal(yp, yp + n_, yp_.begin());
}

void SensitivityResidualCache::update(double t, const double* y, const double* yp) {
  if (cached_at(t, y, yp)) return;
  valid_ = false;
  model_->jacobian(*ws_, t, y, yp, 0.0, Fy_.data());
  model_->jacobian(*ws_, t, y, yp, kCj, Fyp_.data());
  for (std::size_t k = 0; k < Fy_.size(); ++k) Fyp_[k] = (Fyp_[k] - Fy_[k]) / kCj;
  for (std::size_t j = 0; j < params_.size(); ++j) model_->residual_param_derivative(*ws_, t, y, yp, params_[j], Fp_.data() + j * n_);
  t_ = t;
  y_.assign(y, y + n_);
  yp_.assign(yp, yp + n_);
  valid_ = true;
  ++evaluations;
}

bool SensitivityResidualCache::residual(int j, const double* s, const double* sp, double* r) const {
  const SparsePattern& p = model_->jacobian_pattern();
  const auto first = Fp_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j) * n_);
  std::copy(first, first + static_cast<std::ptrdiff_t>(n_), r);
  for (int c = 0; c < p.n_cols; ++c) {
    const double sc = s[c], spc = sp[c];
    for (auto k = p.col_ptr[static_cast<std::size_t>(c)]; k < p.col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      r[p.row_ind[kk]] += Fy_[kk] * sc + Fyp_[kk] * spc;
    }
  }
  for (std::size_t i = 0; i < n_; ++i)
    if (!std::isfinite(r[i])) return false;
  return true;
}

}  // namespace edrive
