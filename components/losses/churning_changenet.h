// Churning (no-load paddling) loss of a gear dipping into the oil sump, Changenet-type correlations:
//
//  - form AmesimSideTeeth (physics.md 6.2, thesis eqs. 2.23-2.32 with the corrected dimensionless numbers):
//      T = k_cal (C_side + C_teeth)  [N m]   (P = T |w|; k_cal = loss_scale, 1 = as printed),
//      side:  Re = |w| R_t^2 / nu,  Fr = w^2 R_t / g
//             C_side = K Re^a Fr^(c + c_h R_t/h_e) (V_p/V_0)^d (b/R_t)^e (h_e/R_t)^f  rho w^2 R_t^4 b
//             with three branches: laminar-1 (Re < 2250, X = Re^-0.6 Fr^-0.25 >= 8.7e-3), laminar-2
//             (Re < 2250, X < 8.7e-3), turbulent (Re >= 2250); c_h = 0 in the laminar branches.
//             The undefined "h" of the turbulent Fr exponent is read as the immersion depth h_e.
//      teeth: Re_A = |w| R_p h_t / nu,  Fr_A = w^2 R_p^2 / (g h_t),  Y = Re_A^0.32 Fr_A^-0.23
//             C_teeth = K Re_A^a Fr_A^c (h_t/h_t0)^d (b/h_t0)^e  rho w^2 R_p^3 b h_t, laminar if Y < 12.
//      V_p = b A_seg(R_t, h_e) (immersed volume of the tip cylinder), V_0 = oil volume.
//  - form ChangenetVelex2007 (physics.md 6.3, optional, [R]):
//      T = k_cal 0.5 rho w^2 R_p^3 S_m C_m, S_m = R_p^2 (2 th - sin 2 th) + 2 R_p b th + 2 Z h_t b th / (pi cos alpha),
//      th = acos(1 - h_e/R_p), Re_c = |w| R_p b / nu selects C_m (< 6000 / > 9000, blended in between).
//
// Numerics (so IDA sees a C2 residual):
//  - every regime switch is a blend of the two neighbouring branches with a quintic smoothstep in the
//    logarithm of the switching number: printed branch exactly outside ln(N/N_c) in [-delta, +delta]
//    (delta = blend_width, default 0.05, i.e. a band of about +-5 % around the threshold); for 6.3 the printed
//    gap 6000 <= Re_c <= 9000 is the band.
//  - the dimensionless numbers use the speed floor w_f = softplus_floor(w tanh(w/w_eps), w_eps, w_eps) > w_eps,
//    exact for |w| >> w_eps, so negative powers of Re and Fr stay finite at w -> 0; the torque is
//    T(w_f) tanh(w / w_eps), odd in w. The whole loss T w leaves through the heat port.
//  - oil properties at the heat-port temperature, floored smoothly at T_min (keeps the viscosity law defined
//    for any state the solver may probe).
// Validity: outside a correlation's printed range the model still computes and warns (Component::warn, from
// double evaluations only): the model's warning log counts the operating points / output times it holds at.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "components/losses/sump_geometry.h"
#include "components/lubricant/lubricant.h"
#include "components/lubricant/lubricant_presets.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

enum class ChangenetForm { AmesimSideTeeth, ChangenetVelex2007 };

// Defaults: the eRAD2450 stage-2 wheel (physics.md 6.2: R_t = 113.613 mm, R_p = 111.090 mm, h_t = 6.936 mm;
// erad2450.md: b = 48 mm, z = 76, alpha_n = 18 deg, 1.2 l BOT350M3). h_e = 20 mm and h_t0 are choices [R].
struct ChurningChangenetSpec {
  ChangenetForm form = ChangenetForm::AmesimSideTeeth;
  double tip_radius_m = 0.113613;
  double pitch_radius_m = 0.111090;
  double tooth_height_m = 0.006936;
  double face_width_m = 0.048;
  double tooth_height_ref_m = 6.12e-3;  // h_t0: full-depth tooth height 2.25 m_n of the wheel (m_n = 2.72 mm) [R]
  double teeth = 76.0;                  // Z (6.3 only)
  double pressure_angle_rad = 0.3141592653589793;  // alpha = 18 deg (6.3 only)
  ImmersionSpec immersion = ImmersionSpec::given(0.020, 1.2e-3);
  LubricantSpec oil = lubricants::bot350m3();
  double g_m_s2 = 9.81;        // physics.md 6.2's numbers use 9.81
  double w_eps_rad_s = 0.1;    // zero-speed regularisation
  double blend_width = 0.05;   // delta of the regime blends (in ln of the switching number)
  double T_min_K = 233.15;     // floor of the oil temperature used for properties
  double validity_check_min_speed_rad_s = 1.0;  // no range checks in the regularised standstill region
};

// Dimensionless numbers of physics.md 6.2 (SI; w_abs = |w| [rad/s], nu [m2/s], lengths [m]).
namespace changenet {
template <class S>
S side_reynolds(const S& w_abs, const S& R_t, const S& nu) { return w_abs * R_t * R_t / nu; }
template <class S>
S side_froude(const S& w_abs, const S& R_t, const S& g) { return w_abs * w_abs * R_t / g; }
template <class S>
S teeth_reynolds(const S& w_abs, const S& R_p, const S& h_t, const S& nu) { return w_abs * R_p * h_t / nu; }
template <class S>
S teeth_froude(const S& w_abs, const S& R_p, const S& h_t, const S& g) { return w_abs * w_abs * R_p * R_p / (g * h_t); }
// Teeth regime criterion Y = Re_A^0.32 Fr_A^-0.23 (laminar if Y < 12).
inline double teeth_criterion(double Re_A, double Fr_A) { return std::pow(Re_A, 0.32) * std::pow(Fr_A, -0.23); }
}  // namespace changenet

class ChurningChangenet final : public Element<ChurningChangenet> {
 public:
  ChurningChangenet(const ComponentContext& ctx, const ChurningChangenetSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange;  // the immersed gear's shaft
  ThermalPort heat_port;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S w = v(flange);
    const S w_eps = v(w_eps_);
    const S w_f = softplus_floor(w * tanh(w / w_eps), w_eps, w_eps);
    const S T = softplus_floor(S(v(heat_port)), v(T_min_), 1.0);
    const LubricantState<S> oil = lubricant_at(v, oil_, T);
    const S C = form_ == ChangenetForm::AmesimSideTeeth ? amesim_torque(v, w_f, oil, value_of(w))
                                                        : velex_torque(v, w_f, oil, value_of(w));
    // Diagnosis effect churn_visc_law (0 = nominal): P (nu/nu_ref)^beta.
    const S tau = v(loss_scale_) * pow(oil.nu_mm2_s / v(fx_nu_ref_), v(fx_visc_)) * C * tanh(w / w_eps);
    r.flow(flange) += tau;
    r.flow(heat_port) -= tau * w;
  }

 private:
  // K Re^a Fr^(c + c_h R_t/h_e) (V_p/V_0)^d (b/R_t)^e (h_e/R_t)^f (gear side, physics.md 6.2).
  struct SideBranch {
    ParamRef K, a, c, c_h, d, e, f;
    bool has_c_h = false;
  };
  // K Re_A^a Fr_A^c (h_t/h_t0)^d (b/h_t0)^e (teeth, physics.md 6.2).
  struct TeethBranch {
    ParamRef K, a, c, d, e;
  };
  // K (h/D_p)^a (V_0/D_p^3)^b Fr^c Re^d (b/D_p)^e (physics.md 6.3).
  struct VelexBranch {
    ParamRef K, a, b, c, d, e;
  };
  struct Numbers {  // for the range checks (double only)
    double w = 0, Re = 0, Fr = 0, Re_A = 0, Fr_A = 0, Vp_V0 = 0, b_Rt = 0, he_Rt = 0, b_ht0 = 0, ht_ht0 = 0;
    double h_geo = 0, h_min = 0;
  };

  SideBranch declare_side(const std::string& name, double K, double a, double c, double d, double e, double f,
                          bool with_c_h, double c_h = 0.0);
  TeethBranch declare_teeth(const std::string& name, double K, double a, double c, double d, double e);
  VelexBranch declare_velex(const std::string& name, double K, double a, double b, double c, double d, double e);
  void check_validity(const Numbers& n) const;

  // Blend weight of the upper branch: 0 below N_c e^-delta, 1 above N_c e^+delta (C2 in between).
  template <class S>
  static S upper_weight(const S& ln_N, const S& ln_Nc, const S& delta) {
    return sump::smoothstep5((ln_N - ln_Nc) / (2.0 * delta) + 0.5);
  }

  template <class S>
  S amesim_torque(const LocalView<S>& v, const S& w_f, const LubricantState<S>& oil, double w_value) const {
    using namespace smath;
    const S R_t = v(R_t_), R_p = v(R_p_), h_t = v(h_t_), b = v(b_), h_t0 = v(h_t0_), g = v(g_);
    const S h_e = immersion_depth(v, imm_, R_t);
    const S V_p = b * sump::segment_area(R_t, h_e);
    const S nu = oil.nu_m2_s, rho = oil.rho_kg_m3;
    const S Re = changenet::side_reynolds(w_f, R_t, nu), Fr = changenet::side_froude(w_f, R_t, g);
    const S Re_A = changenet::teeth_reynolds(w_f, R_p, h_t, nu), Fr_A = changenet::teeth_froude(w_f, R_p, h_t, g);
    const S lnRe = log(Re), lnFr = log(Fr), lnReA = log(Re_A), lnFrA = log(Fr_A);
    const S lnV = log(V_p / v(imm_.oil_volume)), lnb = log(b / R_t), lnh = log(h_e / R_t);
    const S delta = v(blend_);

    const S side_scale = rho * w_f * w_f * R_t * R_t * R_t * R_t * b;
    auto side = [&](const SideBranch& k) {
      const S fr_exp = k.has_c_h ? S(v(k.c) + v(k.c_h) * R_t / h_e) : S(v(k.c));
      return v(k.K) * exp(v(k.a) * lnRe + fr_exp * lnFr + v(k.d) * lnV + v(k.e) * lnb + v(k.f) * lnh) * side_scale;
    };
    const S ln_X = v(X_a_) * lnRe + v(X_c_) * lnFr;
    const S s_X = upper_weight(ln_X, S(log(v(X_crit_))), delta);
    const S C_lam = s_X * side(side_lam1_) + (1.0 - s_X) * side(side_lam2_);
    const S s_Re = upper_weight(lnRe, S(log(v(Re_crit_))), delta);
    const S C_side = (1.0 - s_Re) * C_lam + s_Re * side(side_turb_);

    const S teeth_scale = rho * w_f * w_f * R_p * R_p * R_p * b * h_t;
    const S ln_ht = log(h_t / h_t0), ln_bt = log(b / h_t0);
    auto teeth = [&](const TeethBranch& k) {
      return v(k.K) * exp(v(k.a) * lnReA + v(k.c) * lnFrA + v(k.d) * ln_ht + v(k.e) * ln_bt) * teeth_scale;
    };
    const S ln_Y = v(Y_a_) * lnReA + v(Y_c_) * lnFrA;
    const S s_Y = upper_weight(ln_Y, S(log(v(Y_crit_))), delta);
    const S C_teeth = (1.0 - s_Y) * teeth(teeth_lam_) + s_Y * teeth(teeth_turb_);

    if constexpr (std::is_same_v<S, double>) {
      Numbers n;
      n.w = w_value;
      n.Re = Re;
      n.Fr = Fr;
      n.Re_A = Re_A;
      n.Fr_A = Fr_A;
      n.Vp_V0 = V_p / v(imm_.oil_volume);
      n.b_Rt = b / R_t;
      n.he_Rt = h_e / R_t;
      n.b_ht0 = b / h_t0;
      n.ht_ht0 = h_t / h_t0;
      n.h_geo = geometric_immersion_depth(v, imm_, R_t);
      n.h_min = v(imm_.depth_floor);
      check_validity(n);
    }
    return C_side + C_teeth;
  }

  template <class S>
  S velex_torque(const LocalView<S>& v, const S& w_f, const LubricantState<S>& oil, double w_value) const {
    using namespace smath;
    const S R_p = v(R_p_), h_t = v(h_t_), b = v(b_), g = v(g_), R_t = v(R_t_);
    const S h = immersion_depth(v, imm_, R_t);
    const S D_p = 2.0 * R_p;
    // Immersion angle th = acos(1 - h/R_p) (physics.md 6.3), saturating at pi for h >= 2 R_p.
    const S th = value_of(h) >= 2.0 * value_of(R_p) ? S(3.14159265358979323846) : S(acos(1.0 - h / R_p));
    const S S_m = R_p * R_p * (2.0 * th - sin(2.0 * th)) + 2.0 * R_p * b * th +
                  2.0 * v(Z_) * h_t * b * th / (3.14159265358979323846 * cos(v(alpha_)));
    const S nu = oil.nu_m2_s, rho = oil.rho_kg_m3;
    const S Re_c = w_f * R_p * b / nu, Re = w_f * R_p * R_p / nu, Fr = w_f * w_f * R_p / g;
    const S ln_h = log(h / D_p), ln_V = log(v(imm_.oil_volume) / (D_p * D_p * D_p)), ln_b = log(b / D_p);
    const S lnRe = log(Re), lnFr = log(Fr);
    auto Cm = [&](const VelexBranch& k) {
      return v(k.K) * exp(v(k.a) * ln_h + v(k.b) * ln_V + v(k.c) * lnFr + v(k.d) * lnRe + v(k.e) * ln_b);
    };
    const S lo = log(v(Re_c_lo_)), hi = log(v(Re_c_hi_));
    const S s = sump::smoothstep5((log(Re_c) - lo) / (hi - lo));
    const S C_m = (1.0 - s) * Cm(velex_lo_) + s * Cm(velex_hi_);
    if constexpr (std::is_same_v<S, double>) {
      Numbers n;
      n.w = w_value;
      n.h_geo = geometric_immersion_depth(v, imm_, R_t);
      n.h_min = v(imm_.depth_floor);
      check_validity(n);
    }
    return 0.5 * rho * w_f * w_f * R_p * R_p * R_p * S_m * C_m;
  }

  ChangenetForm form_;
  double check_speed_;
  ParamRef R_t_, R_p_, h_t_, b_, h_t0_, Z_, alpha_, g_, w_eps_, blend_, T_min_;
  ParamRef loss_scale_;  // calibration factor on the churning torque (1 = correlation as printed)
  ParamRef fx_visc_, fx_nu_ref_;  // diagnosis effect churn_visc_law
  LubricantParams oil_;
  ImmersionParams imm_;
  // 6.2
  SideBranch side_lam1_, side_lam2_, side_turb_;
  ParamRef Re_crit_, X_crit_, X_a_, X_c_;
  TeethBranch teeth_lam_, teeth_turb_;
  ParamRef Y_crit_, Y_a_, Y_c_;
  // 6.3
  VelexBranch velex_lo_, velex_hi_;
  ParamRef Re_c_lo_, Re_c_hi_;
};

}  // namespace edrive
