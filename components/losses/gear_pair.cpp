#include "components/losses/gear_pair.h"

#include <cmath>

#include <fmt/format.h>

#include "lib/effect.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "mesh_mu_scale",
                       .component = "mesh (GearPair)",
                       .mechanism = "mean mesh friction level (scale)",
                       .source = "Niemann / ISO/TR 14179-2 mu_mZ scatter; thesis gear factor 0.5-0.6",
                       .beta_min = -0.7,
                       .beta_max = 0.7,
                       .expected_sign = 0,
                       .admissible = Range::at_least(-0.95),
                       .law = "mesh friction level: P (1 + beta)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "mesh_mu_visc_law",
                       .component = "mesh (GearPair)",
                       .mechanism = "viscosity law: friction rises as the oil thins (mixed lubrication)",
                       .source = "ISO/TR 13989 / Schlenk eta^-0.05 vs mixed-film data",
                       .beta_min = -1.0,
                       .beta_max = 1.5,
                       .expected_sign = 1,
                       .admissible = Range::closed(-3.0, 3.0),
                       .law = "mixed lubrication: P (nu/nu_ref)^-beta",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "mesh_mu_speed_law",
                       .component = "mesh (GearPair)",
                       .mechanism = "speed law: sliding-speed exponent of the friction law",
                       .source = "Benedict-Kelley vs Niemann v^-0.2 exponents",
                       .beta_min = -1.0,
                       .beta_max = 1.0,
                       .expected_sign = 0,
                       .admissible = Range::closed(-3.0, 3.0),
                       .law = "sliding-speed law: P (w/w_ref)^beta",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

EDRIVE_DECLARE_EFFECT({.id = "mesh_rolling_film",
                       .component = "mesh (GearPair)",
                       .mechanism = "EHL rolling loss missing (speed law ~ (nu w)^0.7)",
                       .source = "Dowson-Higginson film, physics.md 5",
                       .beta_min = 0.0,
                       .beta_max = 20.0,
                       .expected_sign = 1,
                       .admissible = Range::closed(-10.0, 100.0),
                       .law = "EHL rolling loss: + beta c (nu w)^0.7 b",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

std::string to_string(MeshLossMethod method) {
  return method == MeshLossMethod::Niemann ? "Niemann" : "sliding+rolling";
}

GearPair::GearPair(const ComponentContext& ctx, const gear::HelicalGearPairSpec& spec, MeshLossMethod method,
                   const GearPairOptions& o)
    : Element(ctx),
      z1_(spec.z1),
      z2_(spec.z2),
      u_(static_cast<double>(spec.z2) / static_cast<double>(spec.z1 != 0 ? spec.z1 : 1)),
      h1_(gear::hand_sign(spec.pinion_hand)),
      method_(method),
      hv_form_(o.H_V_form) {
  const auto in = gear::to_si(spec);
  gear::check_helical_gear_pair(name(), in);  // e.g. a <= r_b1 + r_b2 (physics.md 3.2)
  if (!(o.T_oil_max_K > o.T_oil_min_K))
    throw ModelError(fmt::format("component '{}': T_oil_max ({} K) must exceed T_oil_min ({} K)", name(), o.T_oil_max_K,
                                 o.T_oil_min_K));

  // Geometry (physics.md 3.1; erad2450.md "Gears"), declared in the data-sheet units mm and deg and converted to SI
  // in geometry_input(). z1, z2 fix the kinematic ratio and are not parameters.
  m_n_ = parameter("m_n", "mm", spec.m_n_mm, Range::positive(), "normal module");
  alpha_n_ = parameter("alpha_n", "deg", spec.alpha_n_deg, Range{0.0, 90.0, true, true}, "normal pressure angle");
  beta_ = parameter("beta", "deg", spec.beta_deg, Range{0.0, 90.0, false, true}, "helix angle (reference circle)");
  b1_ = parameter("b1", "mm", spec.b1_mm, Range::positive(), "pinion face width");
  b2_ = parameter("b2", "mm", spec.b2_mm, Range::positive(), "wheel face width");
  d_a1_ = parameter("d_a1", "mm", spec.d_a1_mm, Range::positive(), "pinion tip diameter");
  d_a2_ = parameter("d_a2", "mm", spec.d_a2_mm, Range::positive(), "wheel tip diameter");
  a_ = parameter("a", "mm", spec.a_mm, Range::positive(), "centre distance (must exceed r_b1 + r_b2)");

  if (method_ == MeshLossMethod::Niemann) {  // physics.md 4.3
    const auto& c = o.niemann;
    n_mu_0_ = parameter("mu_0", "1", c.mu_0, Range::positive(), "mu_mZ coefficient (thesis eq. 2.6: 0.045)");
    n_K_A_ = parameter("K_A", "1", c.K_A, Range::positive(), "application factor");
    n_X_L_ = parameter("X_L", "1", c.X_L, Range::positive(), "lubricant factor (mineral oil 1.0)");
    n_c_XR_ = parameter("c_XR", "1", c.c_XR, Range::positive(), "roughness factor coefficient, X_R = c_XR (R_a/rho)^0.25");
    n_R_a_ = parameter("R_a", "um", c.R_a_m * 1e6, Range::positive(), "mean roughness (R_a1 + R_a2)/2");
    n_mu_max_ = parameter("mu_max", "1", c.mu_max, Range::positive(), "smooth cap of mu_mZ");
    n_v_min_ = parameter("v_Sigma_min", "m/s", c.v_min_m_s, Range::positive(), "smooth floor of v_SigmaC");
  } else {  // physics.md 5
    const auto& c = o.sliding_rolling;
    s_c_BK_ = parameter("c_BK", "1", c.c_BK, Range::positive(), "Benedict-Kelley coefficient (0.0127)");
    s_k_BK_ = parameter("k_BK", "m2/s2", c.k_BK, Range::positive(), "Benedict-Kelley SI constant (0.02966)");
    s_f_max_ = parameter("f_g_max", "1", c.f_max, Range::positive(), "smooth cap of f_g");
    s_f_width_ = parameter("f_g_width", "1", c.f_width, Range::positive(), "softplus width of the f_g >= 0 guard");
    s_E_ = parameter("E", "Pa", c.E_Pa, Range::positive(), "Young's modulus of both gears");
    s_nu_ = parameter("nu_Poisson", "1", c.nu_Poisson, Range{0.0, 0.5, false, true}, "Poisson's ratio of both gears");
    s_c_DH_ = parameter("c_DH", "1", c.c_DH, Range::positive(), "Dowson-Higginson film coefficient (2.65)");
    s_c_r_ = parameter("c_r", "N/m2", c.c_r_N_m2, Range::non_negative(), "rolling-force coefficient (9.0e7)");
    s_F_nu_min_ = parameter("F_nu_min", "N/m", c.F_nu_min_N_m, Range::positive(), "floor of the load per contact length");
  }
  loss_scale_ = parameter("loss_scale", "1", 1.0, Range::non_negative(), "calibration factor on the mesh loss (1 = nominal)");
  // Diagnosis effects (diagnosis.md catalogue); 0 is the nominal model.
  fx_mu_scale_ = effect("mesh_mu_scale");
  fx_mu_visc_ = effect("mesh_mu_visc_law");
  fx_mu_speed_ = effect("mesh_mu_speed_law");
  fx_film_ = effect("mesh_rolling_film");
  fx_nu_ref_ = parameter("effect.nu_ref", "mm2/s", o.lubricant.nu40_mm2_s, Range::positive(), "reference viscosity of the effect laws");
  fx_w_ref_ = parameter("effect.w_ref", "rad/s", 100.0, Range::positive(), "reference pinion speed of the effect laws");
  fx_c_film_ = parameter("effect.c_film", "W/(m.(mm2/s.rad/s)^0.7)", 1.0, Range::positive(), "scale of the rolling-film effect");
  w_eps_ = parameter("w_eps", "rad/s", o.w_eps_rad_s, Range::positive(), "speed scale of the smooth sign of the loss");
  T_eps_ = parameter("T_eps", "N.m", o.T_eps_N_m, Range::positive(), "torque scale of the smooth |tau| (zero load)");
  P_eps_ = parameter("P_eps", "W", o.P_eps_W, Range::positive(), "power scale of the motor/generator blend");
  T_min_ = parameter("T_oil_min", "K", o.T_oil_min_K, Range::positive(), "lower clamp of the property temperature");
  T_max_ = parameter("T_oil_max", "K", o.T_oil_max_K, Range::positive(), "upper clamp of the property temperature");
  T_width_ = parameter("T_oil_width", "K", o.T_oil_width_K, Range::positive(), "smoothing width of the clamp");
  oil_ = declare_lubricant(*this, "oil", o.lubricant);

  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  heat_port = optional_heat_port("heat_port", 313.15);
  tau_a = variable("tau_a", "N.m", VarKind::Algebraic, 10.0, 0.0);
  F_t1 = signal_output("F_t1", "N", 1000.0);
  F_r1 = signal_output("F_r1", "N", 1000.0);
  F_a1 = signal_output("F_a1", "N", 1000.0);
  F_t2 = signal_output("F_t2", "N", 1000.0);
  F_r2 = signal_output("F_r2", "N", 1000.0);
  F_a2 = signal_output("F_a2", "N", 1000.0);
  kinematic_ratio(flange_a, flange_b, u_);
}

std::string GearPair::type_name() const { return "GearPair"; }


gear::HelicalGearPairGeometry<double> GearPair::geometry() const {
  gear::HelicalGearPairSpec spec;
  spec.z1 = static_cast<int>(z1_);
  spec.z2 = static_cast<int>(z2_);
  spec.m_n_mm = value(m_n_);
  spec.alpha_n_deg = value(alpha_n_);
  spec.beta_deg = value(beta_);
  spec.b1_mm = value(b1_);
  spec.b2_mm = value(b2_);
  spec.d_a1_mm = value(d_a1_);
  spec.d_a2_mm = value(d_a2_);
  spec.a_mm = value(a_);
  return gear::helical_gear_geometry(gear::to_si(spec));
}

void GearPair::check_validity(const LocalView<double>& v, const gear::HelicalGearPairGeometry<double>& g, double w_a) const {
  if (listening_warning_log() == nullptr) return;  // a trial state of the solver
  const double T = v(heat_port), T_min = v(T_min_), T_max = v(T_max_);
  if (T < T_min || T > T_max)
    warn(fmt::format("oil temperature outside [{:.0f}, {:.0f}] degC: the loss laws use the oil at the clamped temperature",
                     T_min - 273.15, T_max - 273.15),
         "T = {:.1f} degC", T - 273.15);
  if (method_ != MeshLossMethod::Niemann) return;
  // physics.md 4.2(a): Ohlendorf's H_V holds for 1 <= eps_alpha < 2, eps_1 <= 1, eps_2 <= 1 (a geometry property).
  if (hv_form_ == gear::GearLossFactorForm::Ohlendorf && !(g.eps_alpha >= 1.0 && g.eps_alpha < 2.0 && g.eps_1 <= 1.0 && g.eps_2 <= 1.0))
    warn("Ohlendorf gear loss factor H_V used outside 1 <= eps_alpha < 2, eps_1 <= 1, eps_2 <= 1 (physics.md 4.2); "
         "the rigid-sharing form holds for any contact ratio",
         "eps_alpha = {:.4g}, eps_1 = {:.4g}, eps_2 = {:.4g}", g.eps_alpha, g.eps_1, g.eps_2);
  // physics.md 4.3: mu_mZ diverges as v_SigmaC -> 0 and is floored at v_min (0.5 m/s). Not at standstill (|w_a| < 1
  // rad/s), where the regularised loss vanishes anyway.
  const double v_Sigma = 2.0 * std::abs(w_a) * g.rho_1C, v_min = niemann_coefficients(v).v_min_m_s;
  if (std::abs(w_a) >= 1.0 && v_Sigma < v_min)
    warn(fmt::format("sum velocity v_SigmaC below {:g} m/s, where the Niemann friction coefficient diverges "
                     "(physics.md 4.3); v_SigmaC is floored there", v_min),
         "v_SigmaC = {:.3g} m/s", v_Sigma);
}

}  // namespace edrive

namespace {
// eRAD2450 stage 1 (erad2450.md "Gears"; centre distance 104.0 mm, physics.md 3.2).
edrive::gear::HelicalGearPairSpec erad2450_stage1() {
  return {27, 79, 1.86, 18.0, 18.0, 42.0, 39.0, 58.411, 158.08, 104.0, edrive::gear::GearHand::Right};
}
}  // namespace

EDRIVE_REGISTER_COMPONENT(GearPair, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::GearPair>("mesh", erad2450_stage1(), edrive::MeshLossMethod::Niemann);
})
// The same component with the other loss law, so the generic Jacobian test covers both.
EDRIVE_REGISTER_COMPONENT(GearPairSlidingRolling, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::GearPair>("mesh", erad2450_stage1(), edrive::MeshLossMethod::SlidingRolling);
})
