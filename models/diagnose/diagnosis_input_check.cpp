#include "models/diagnose/diagnosis_input_check.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::diagnose {

namespace {

void validate_points(const Input& in) {
  const std::size_t n = in.obs.size(), m = in.effects.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Observation& o = in.obs[i];
    const std::string where = fmt::format("diagnose: point {} (T = {} N m, n = {} rpm, oil {} degC)", i, o.output_torque_Nm,
                                          o.output_speed_rpm, o.oil_temp_C);
    if (!std::isfinite(o.output_torque_Nm) || !std::isfinite(o.output_speed_rpm) || !std::isfinite(o.oil_temp_C))
      throw InputError(where + ": non-finite operating condition");
    if (!(o.measured_W > 0.0) || !std::isfinite(o.measured_W)) throw InputError(fmt::format("{}: measured loss {} W must be > 0", where, o.measured_W));
    if (!(o.sigma_W > 0.0) || !std::isfinite(o.sigma_W)) throw InputError(fmt::format("{}: sigma {} W must be > 0", where, o.sigma_W));
    if (!std::isfinite(o.model_W)) throw InputError(where + ": non-finite model loss");
    if (o.mode != 0 && o.mode != 1) throw InputError(fmt::format("{}: mode {} (0 motor, 1 generator)", where, o.mode));
    for (std::size_t j = 0; j < m; ++j)
      if (!std::isfinite(in.signatures_W(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))))
        throw InputError(fmt::format("{}: non-finite signature of effect '{}'", where, in.effects[j].id));
  }
}

void validate_catalogue(const std::vector<EffectInfo>& effects) {
  std::set<std::string> ids;
  for (const auto& e : effects) {
    if (e.id.empty()) throw InputError("diagnose: an effect without an id");
    if (!ids.insert(e.id).second) throw InputError(fmt::format("diagnose: effect '{}' appears twice", e.id));
    if (!(e.beta_min <= e.beta_max)) throw InputError(fmt::format("diagnose: effect '{}': beta_min {} > beta_max {}", e.id, e.beta_min, e.beta_max));
    if (e.expected_sign < -1 || e.expected_sign > 1) throw InputError(fmt::format("diagnose: effect '{}': expected_sign {} (use -1, 0, +1)", e.id, e.expected_sign));
  }
}

void validate_options(const Options& o) {
  if (o.folds < 1 || o.bootstrap < 0 || o.max_effects < 0 || o.region_min_points < 1 || o.region_depth < 0 || o.region_depth > 3 || o.nonlinear_trials < 0 || o.region_permutations < 0 || !(o.min_cv_gain >= 0.0) ||
      !(o.confound_cos > 0.0 && o.confound_cos <= 1.0) || !(o.detectable_chi2 > 0.0))
    throw InputError("diagnose: invalid options (folds >= 1, bootstrap >= 0, max_effects >= 0, 0 < confound_cos <= 1, ...)");
}

}  // namespace

void validate_diagnosis_input(const Input& in) {
  const std::size_t n = in.obs.size(), m = in.effects.size();
  if (n < 3) throw InputError(fmt::format("diagnose: {} measured points; at least 3 are needed", n));
  if (static_cast<std::size_t>(in.signatures_W.rows()) != n || static_cast<std::size_t>(in.signatures_W.cols()) != m)
    throw InputError(fmt::format("diagnose: the signature matrix is {} x {}, expected {} points x {} effects", in.signatures_W.rows(),
                                 in.signatures_W.cols(), n, m));
  validate_points(in);
  validate_catalogue(in.effects);
  validate_options(in.options);
}

}  // namespace edrive::diagnose
