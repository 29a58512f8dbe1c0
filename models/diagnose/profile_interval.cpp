#include "models/diagnose/profile_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace edrive::diagnose {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Stopping rules of a profile point. An end located to 1e-4 SE needs sqrt(delta chi^2) to 1e-4 s, i.e. chi^2 to
// about 2 x 1.96 x 1e-4 s^2 = 4e-4 s^2; a last relative cost change of 1e-10 (chi^2 is 10 .. 10^4 here) is far
// below that, and stops Levenberg-Marquardt before it chases the steady-state solver's noise.
constexpr MinimiseTolerances kProfilePoint{1e-10, 1e-10, 1e-8};

class ProfileSearch {
 public:
  ProfileSearch(RefitCost& cost, const RefitProblem& p, const ProfileSetup& s, std::size_t j, int side)
      : cost_(cost), p_(p), s_(s), j_(j), side_(side), hat_(s.optimum[j]), bound_(side < 0 ? p.lower[j] : p.upper[j]),
        last_t_(hat_), last_y_(s.optimum) {
    step_ = s.target * s.se_raw[j];
    if (!(step_ > 0.0) || !std::isfinite(step_)) step_ = 0.1 * std::max(1e-6, std::abs(hat_));
    tol_t_ = s.tolerance_se * s.inflation * step_ / s.target;  // = tolerance_se x SE when the SE is known
  }

  ProfileEnd run();

 private:
  double clip(double t) const { return side_ < 0 ? std::max(t, bound_) : std::min(t, bound_); }
  bool converged(double gt, double slope) const { return std::abs(gt) <= tol_t_ * std::abs(slope); }
  std::vector<double> predicted(double t) const;
  double g(double t);
  ProfileEnd regula_falsi(double a, double fa, double b, double fb);

  RefitCost& cost_;
  const RefitProblem& p_;
  const ProfileSetup& s_;
  const std::size_t j_;
  const int side_;
  const double hat_, bound_;
  double step_ = 0.0, tol_t_ = 0.0;
  double last_t_;                // the last solved profile point and its betas
  std::vector<double> last_y_;
};

// The other betas at t from the last solved point: for a quadratic chi^2 their optimum moves by
// C_ij / C_jj per unit of beta_j.
std::vector<double> ProfileSearch::predicted(double t) const {
  std::vector<double> y = last_y_;
  const auto jj = static_cast<Eigen::Index>(j_);
  if (s_.covariance.size() == 0 || !(s_.covariance(jj, jj) > 0.0)) return y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (i == j_) continue;
    const double slope = s_.covariance(static_cast<Eigen::Index>(i), jj) / s_.covariance(jj, jj);
    y[i] = std::clamp(last_y_[i] + slope * (t - last_t_), p_.lower[i], p_.upper[i]);
  }
  return y;
}

double ProfileSearch::g(double t) {
  std::vector<double> y = predicted(t);
  y[j_] = t;
  const double c = minimise(cost_, p_, y, static_cast<int>(j_), s_.max_iterations, kProfilePoint);
  if (!std::isfinite(c)) return kNaN;
  last_t_ = t;
  last_y_ = y;
  return std::sqrt(std::max(0.0, c - s_.chi2_min)) - s_.target;
}

ProfileEnd ProfileSearch::run() {
  double t0 = hat_, g0 = -s_.target;
  double t1 = clip(hat_ + side_ * step_);
  if (t1 == hat_) return {bound_, true};
  double g1 = g(t1);
  // Secant steps outwards until g changes sign (at most four times the present distance per step).
  for (int it = 0; it < 30 && std::isfinite(g1) && g1 < 0.0 && t1 != bound_; ++it) {
    const double slope = (g1 - g0) / (t1 - t0);
    if (converged(g1, slope)) return {t1, false};
    double tn = slope * side_ > 0.0 ? t1 - g1 / slope : t1 + 3.0 * (t1 - t0);
    const double far = hat_ + 4.0 * (t1 - hat_);
    tn = side_ > 0 ? std::min(tn, far) : std::max(tn, far);
    t0 = t1;
    g0 = g1;
    t1 = clip(tn);
    g1 = g(t1);
  }
  if (!std::isfinite(g1)) return {t0, true};
  if (g1 < 0.0) return {bound_, true};
  return regula_falsi(t0, g0, t1, g1);
}

// Illinois regula falsi on the bracket [a (g < 0), b (g >= 0)]; stops when the secant puts the root within the
// tolerance of the last point.
ProfileEnd ProfileSearch::regula_falsi(double a, double fa, double b, double fb) {
  if (converged(fb, (fb - fa) / (b - a))) return {b, false};
  double ci = b, tp = b, gp = fb;
  int last = 0;
  for (int it = 0; it < 60; ++it) {
    const double c = (a * fb - b * fa) / (fb - fa);
    if (c == tp) break;
    const double fc = g(c);
    if (!std::isfinite(fc)) break;
    ci = c;
    const double slope = (fc - gp) / (c - tp);
    tp = c;
    gp = fc;
    if (converged(fc, slope)) break;
    if (fc < 0.0) {
      a = c;
      fa = fc;
      if (last == -1) fb *= 0.5;
      last = -1;
    } else {
      b = c;
      fb = fc;
      if (last == +1) fa *= 0.5;
      last = +1;
    }
    if (std::abs(b - a) <= tol_t_) break;
  }
  return {ci, false};
}

}  // namespace

ProfileEnd profile_end(RefitCost& cost, const RefitProblem& p, const ProfileSetup& s, std::size_t j, int side) {
  return ProfileSearch(cost, p, s, j, side).run();
}

}  // namespace edrive::diagnose
