#include "components/losses/loss_map_gearbox.h"

#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

LossMapGearbox::LossMapGearbox(const ComponentContext& ctx, double ratio, Table3D table, double w_eps_rad_s)
    : Element(ctx), u_(ratio), table_(std::make_shared<const Table3D>(std::move(table))) {
  if (!std::isfinite(ratio) || ratio <= 0.0)
    throw ModelError(fmt::format("component '{}': ratio must be finite and > 0 (got {})", name(), ratio));
  if (table_->axes()[1].front() < 0.0)
    throw ModelError(fmt::format("component '{}': the loss table's speed axis must be >= 0 rad/s", name()));
  loss_scale_ = parameter("loss_scale", "1", 1.0, Range::non_negative(), "calibration factor on the mapped loss");
  w_eps_ = parameter("w_eps", "rad/s", w_eps_rad_s, Range::positive(), "regularisation speed of the loss torque sign");
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  heat_port = optional_heat_port("heat_port", 313.15);
  tau_b = variable("tau_b", "N.m", VarKind::Algebraic, 100.0);
  kinematic_ratio(flange_a, flange_b, ratio);
}

std::string LossMapGearbox::type_name() const { return "LossMapGearbox"; }

void LossMapGearbox::note_range(double T, double w, double tq) const {
  const auto& ax = table_->axes();
  // Beyond 10 % of an axis' span (Newton iterates may step a little outside; the edge value is then fine).
  auto outside = [](const std::vector<double>& a, double x) {
    const double m = 0.1 * (a.back() - a.front());
    return x < a.front() - m || x > a.back() + m;
  };
  // Below the lowest speed the loss torque is held (the tanh takes it to zero at standstill): not an excursion.
  if (outside(ax[0], T) || w > ax[1].back() + 0.1 * (ax[1].back() - ax[1].front()) || outside(ax[2], tq))
    warn("loss map evaluated outside its grid; edge values held", "T = {:.1f} degC, n_out = {:.0f} rpm, T_out = {:.0f} N m",
         T - 273.15, w * 30.0 / M_PI, tq);
}

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(LossMapGearbox, [](edrive::System& s) -> edrive::Component& {
  // A small analytic map: T_L = 1 N m + 0.02 T_out + 0.001 N m s w (+ a mild temperature fall).
  std::vector<double> T = {273.15, 313.15, 373.15}, w = {0.0, 50.0, 200.0}, tq = {-3000.0, 0.0, 3000.0};
  std::vector<double> vals;
  for (double Tk : T)
    for (double wk : w)
      for (double q : tq) vals.push_back((1.0 + 0.02 * std::abs(q) + 0.001 * wk) * (1.2 - 0.002 * (Tk - 273.15)));
  edrive::Table3D table("registry loss map", {T, w, tq}, vals, edrive::Interpolation::Linear, edrive::Extrapolation::Hold);
  return s.add<edrive::LossMapGearbox>("map_gearbox", 8.895, std::move(table));
})
