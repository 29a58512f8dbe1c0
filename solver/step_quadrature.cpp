#include "solver/step_quadrature.h"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive {

StepQuadrature::StepQuadrature(std::size_t n, double rtol, std::vector<double> atol, int max_depth)
    : n_(n), rtol_(rtol), atol_(std::move(atol)), max_depth_(max_depth) {
  if (atol_.size() != n_)
    throw ModelError(fmt::format("step quadrature: {} absolute tolerances for {} meters", atol_.size(), n_));
  if (!(rtol_ >= 0.0)) throw ModelError(fmt::format("step quadrature: rtol must be >= 0 (got {})", rtol_));
}

void StepQuadrature::simpson(double a, double b, const std::vector<double>& fa, const std::vector<double>& fm,
                             const std::vector<double>& fb, std::vector<double>& out) const {
  out.resize(n_);
  const double h6 = (b - a) / 6.0;
  for (std::size_t i = 0; i < n_; ++i) out[i] = h6 * (fa[i] + 4.0 * fm[i] + fb[i]);
}

void StepQuadrature::integrate(double a, double b, const double* f_a, const double* f_b, const Rates& rates, double* sums) {
  if (n_ == 0 || !(b > a)) return;
  Piece p{a, b, std::vector<double>(f_a, f_a + n_), std::vector<double>(n_), std::vector<double>(f_b, f_b + n_), {}, 0};
  rates(0.5 * (a + b), p.fm.data());
  ++evaluations_;
  simpson(a, b, p.fa, p.fm, p.fb, p.whole);
  // The tolerance weights use the meter's value at the step's end, estimated from the whole-step rule.
  std::vector<double> at_end(sums, sums + n_);
  for (std::size_t i = 0; i < n_; ++i) at_end[i] += p.whole[i];
  std::vector<double> add(n_, 0.0);
  refine(p, b - a, at_end.data(), rates, add.data());
  for (std::size_t i = 0; i < n_; ++i) sums[i] += add[i];
}

// Halves p; accepts the halves (combined by Richardson into Boole's rule) where they agree with p's rule.
void StepQuadrature::refine(const Piece& p, double step_length, const double* sums_at_end, const Rates& rates, double* add) {
  const double m = 0.5 * (p.a + p.b);
  Piece left{p.a, m, p.fa, std::vector<double>(n_), p.fm, {}, p.depth + 1};
  Piece right{m, p.b, p.fm, std::vector<double>(n_), p.fb, {}, p.depth + 1};
  rates(0.5 * (p.a + m), left.fm.data());
  rates(0.5 * (m + p.b), right.fm.data());
  evaluations_ += 2;
  simpson(left.a, left.b, left.fa, left.fm, left.fb, left.whole);
  simpson(right.a, right.b, right.fa, right.fm, right.fb, right.whole);
  const double share = (p.b - p.a) / step_length;
  bool accepted = true;
  for (std::size_t i = 0; i < n_ && accepted; ++i) {
    const double diff = left.whole[i] + right.whole[i] - p.whole[i];
    accepted = std::abs(diff) <= 15.0 * share * (rtol_ * std::abs(sums_at_end[i]) + atol_[i]);
  }
  if (accepted || p.depth + 1 >= max_depth_) {
    if (!accepted) ++unconverged_;
    for (std::size_t i = 0; i < n_; ++i) {
      const double halves = left.whole[i] + right.whole[i];
      add[i] += halves + (halves - p.whole[i]) / 15.0;
    }
    return;
  }
  ++refinements_;
  refine(left, step_length, sums_at_end, rates, add);
  refine(right, step_length, sums_at_end, rates, add);
}

}  // namespace edrive
