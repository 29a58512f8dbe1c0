#include "models/gearbox/gearbox_consistency.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "components/losses/helical_gear_geometry.h"
#include "lib/error.h"
#include "models/gearbox/gear_pair_spec.h"

namespace edrive::gearbox {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

[[noreturn]] void fail(const GearboxSpec& g, const std::string& path, const std::string& problem) {
  throw InputError(fmt::format("{}: {}: {}", g.source, path, problem));
}

std::size_t gear_index(const GearboxSpec& g, const std::string& id) {
  for (std::size_t i = 0; i < g.gears.size(); ++i)
    if (g.gears[i].id == id) return i;
  throw InputError(fmt::format("{}: no gear '{}'", g.source, id));
}

const BearingSpec& bearing(const GearboxSpec& g, const std::string& id) {
  for (const auto& b : g.bearings)
    if (b.id == id) return b;
  throw InputError(fmt::format("{}: no bearing '{}'", g.source, id));
}

// Base radius r_b = d cos(alpha_t) / 2 with d = z m_n / cos(beta) (ISO 21771).
double base_radius_mm(const GearSpec& s) {
  const double beta = s.beta_deg * kDeg;
  const double alpha_t = std::atan(std::tan(s.alpha_n_deg * kDeg) / std::cos(beta));
  return 0.5 * s.z * s.m_n_mm / std::cos(beta) * std::cos(alpha_t);
}

// Two parts centred at x1, x2 with widths w1, w2 overlap when their centres are closer than half the width sum.
bool overlap(double x1, double w1, double x2, double w2) { return std::abs(x1 - x2) < 0.5 * (w1 + w2); }

// A gear's face must not run into a bearing on its shaft. Tapered roller bearings are left out: their x_mm may
// be the pressure centre, which lies up to about a ring width away from the middle of the rings.
void check_gear_clears_bearings(const GearboxSpec& g, std::size_t i) {
  const GearSpec& s = g.gears[i];
  for (const auto& b : g.bearings) {
    if (b.shaft != s.shaft || !b.x_mm || b.type == BearingType::TaperedRoller || !(b.B_mm > 0.0)) continue;
    if (overlap(s.x_mm, s.b_mm, *b.x_mm, b.B_mm))
      fail(g, fmt::format("/gears/{}/x_mm", i), fmt::format("gear '{}' (x {} mm, width {} mm) overlaps bearing '{}' (x {} mm, width {} mm) on shaft '{}'",
                                                            s.id, s.x_mm, s.b_mm, b.id, *b.x_mm, b.B_mm, s.shaft));
  }
}

void check_gear(const GearboxSpec& g, std::size_t i) {
  const GearSpec& s = g.gears[i];
  const std::string at = fmt::format("/gears/{}", i);
  if (s.d_f_mm > 0.0 && !(s.d_f_mm < s.d_a_mm))
    fail(g, at + "/d_f_mm", fmt::format("root diameter {} mm is not below the tip diameter d_a_mm = {} mm", s.d_f_mm, s.d_a_mm));
  // Without involute flank above the base circle the tooth cannot mesh.
  const double d_b = 2.0 * base_radius_mm(s);
  if (!(s.d_a_mm > d_b)) fail(g, at + "/d_a_mm", fmt::format("tip diameter {} mm is not above the base diameter {:.3f} mm", s.d_a_mm, d_b));
  for (std::size_t k = 0; k < i; ++k) {
    const GearSpec& o = g.gears[k];
    if (o.shaft == s.shaft && overlap(s.x_mm, s.b_mm, o.x_mm, o.b_mm))
      fail(g, at + "/x_mm", fmt::format("gear '{}' (x {} mm, width {} mm) overlaps gear '{}' (x {} mm, width {} mm) on shaft '{}'", s.id,
                                        s.x_mm, s.b_mm, o.id, o.x_mm, o.b_mm, s.shaft));
  }
}

// The gap between the tip circle of one gear and the root circle of its mate, on the line of centres.
void check_root_clearance(const GearboxSpec& g, const std::string& at, double a, const GearSpec& tip, const GearSpec& root) {
  if (!(root.d_f_mm > 0.0)) return;  // no root diameter given
  const double c = a - 0.5 * tip.d_a_mm - 0.5 * root.d_f_mm;
  if (!(c > 0.0))
    fail(g, at, fmt::format("root clearance a - d_a/2 ('{}') - d_f/2 ('{}') = {} - {} - {} = {:.3f} mm must be > 0 (the tip hits the root)",
                            tip.id, root.id, a, 0.5 * tip.d_a_mm, 0.5 * root.d_f_mm, c));
}

void check_stage(const GearboxSpec& g, std::size_t i) {
  const StageSpec& st = g.stages[i];
  const std::size_t ip = gear_index(g, st.pinion), iw = gear_index(g, st.wheel);
  const GearSpec &p = g.gears[ip], &w = g.gears[iw];
  const std::string at = fmt::format("/stages/{}", i);
  const double a = st.centre_distance_mm;
  if (p.alpha_n_deg != w.alpha_n_deg)
    fail(g, at + "/wheel", fmt::format("normal pressure angle {} deg differs from the pinion's {} deg", w.alpha_n_deg, p.alpha_n_deg));
  const double rb = base_radius_mm(p) + base_radius_mm(w);
  if (!(a > rb))
    fail(g, at + "/centre_distance_mm", fmt::format("centre distance {} mm of stage '{}' is not above the sum of the base radii r_b1 + r_b2 = "
                                                    "{:.3f} mm (no involute mesh)", a, st.id, rb));
  const double ra = 0.5 * (p.d_a_mm + w.d_a_mm);
  if (!(a < ra))
    fail(g, at + "/centre_distance_mm", fmt::format("centre distance {} mm of stage '{}' is not below the sum of the tip radii {:.3f} mm (the teeth "
                                                    "do not reach each other)", a, st.id, ra));
  check_root_clearance(g, at + "/centre_distance_mm", a, p, w);
  check_root_clearance(g, at + "/centre_distance_mm", a, w, p);
  if (!overlap(p.x_mm, p.b_mm, w.x_mm, w.b_mm))
    fail(g, fmt::format("/gears/{}/x_mm", iw), fmt::format("the faces of '{}' (x {} mm, width {} mm) and '{}' (x {} mm, width {} mm) of stage '{}' "
                                                           "do not overlap axially", p.id, p.x_mm, p.b_mm, w.id, w.x_mm, w.b_mm, st.id));
}

// The remaining mesh conditions (interference, contact ratio >= 1) as the gear-pair component checks them.
void check_mesh(const GearboxSpec& g, std::size_t i) {
  const StageSpec& st = g.stages[i];
  try {
    (void)gear::helical_gear_geometry(st.id, gear_pair_spec(g, st));
  } catch (const ModelError& e) {
    fail(g, fmt::format("/stages/{}", i), e.what());
  }
}

void check_support(const GearboxSpec& g, std::size_t i) {
  const ShaftSupportSpec& s = g.supports[i];
  const std::string at = fmt::format("/supports/{}", i);
  for (std::size_t k = 0; k < i; ++k)
    if (g.supports[k].shaft == s.shaft) fail(g, at + "/shaft", fmt::format("shaft '{}' already has a support (/supports/{})", s.shaft, k));
  if (s.bearing_a == s.bearing_b) fail(g, at + "/bearing_b", fmt::format("the same bearing '{}' as bearing_a", s.bearing_b));
  const BearingSpec &a = bearing(g, s.bearing_a), &b = bearing(g, s.bearing_b);
  if (a.x_mm && b.x_mm && (overlap(*a.x_mm, a.B_mm, *b.x_mm, b.B_mm) || *a.x_mm == *b.x_mm))
    fail(g, at + "/bearing_b", fmt::format("bearing '{}' (x {} mm, width {} mm) overlaps bearing '{}' (x {} mm, width {} mm)", b.id,
                                           *b.x_mm, b.B_mm, a.id, *a.x_mm, a.B_mm));
}

void check_churning(const GearboxSpec& g) {
  const ChurningSpec& c = *g.churning;
  const GearSpec& w = g.gear(c.gear);
  const double r_a = 0.5 * w.d_a_mm;
  if (c.immersion == ImmersionModel::Given && !(c.depth_mm <= r_a))
    fail(g, "/churning/depth_mm", fmt::format("immersion depth {} mm exceeds the tip radius d_a/2 = {} mm of gear '{}'", c.depth_mm, r_a, w.id));
  if (c.immersion == ImmersionModel::RectangularSump && !(c.sump_floor_below_axis_mm > r_a))
    fail(g, "/churning/sump_floor_below_axis_mm",
         fmt::format("sump floor {} mm below the axis is not below the tip radius d_a/2 = {} mm of gear '{}' (the wheel would hit the floor)",
                     c.sump_floor_below_axis_mm, r_a, w.id));
  // One oil fill: the churning law and the thermal model must not use two different volumes.
  if (g.thermal && std::abs(c.oil_volume_l - g.thermal->oil_volume_l) > 1e-9 * g.thermal->oil_volume_l)
    fail(g, "/churning/oil_volume_l", fmt::format("oil volume {} l differs from the thermal model's /thermal/oil/volume_l = {} l", c.oil_volume_l,
                                                  g.thermal->oil_volume_l));
}

void check_shafts(const GearboxSpec& g) {
  for (std::size_t i = 0; i < g.couplings.size(); ++i)
    if (g.couplings[i].a == g.couplings[i].b) fail(g, fmt::format("/couplings/{}/b", i), fmt::format("couples shaft '{}' to itself", g.couplings[i].b));
  if (g.input_shaft == g.output_shaft) fail(g, "/output_shaft", fmt::format("'{}' is also the input shaft", g.output_shaft));
}

}  // namespace

void check_consistency(const GearboxSpec& g) {
  check_shafts(g);
  for (std::size_t i = 0; i < g.gears.size(); ++i) check_gear(g, i);
  for (std::size_t i = 0; i < g.gears.size(); ++i) check_gear_clears_bearings(g, i);
  for (std::size_t i = 0; i < g.stages.size(); ++i) check_stage(g, i);
  for (std::size_t i = 0; i < g.stages.size(); ++i) check_mesh(g, i);
  for (std::size_t i = 0; i < g.supports.size(); ++i) check_support(g, i);
  if (g.churning) check_churning(g);
}

}  // namespace edrive::gearbox
