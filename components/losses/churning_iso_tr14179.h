// Churning (no-load splash) loss of a dip-lubricated gear by ISO/TR 14179-2 as used by KISSsoft
// (physics.md 6.1, thesis eqs. 2.17-2.20; origin: Mauz splash model; constants [R]):
//
//   T_H  = C_Sp C_1 exp(C_2 v_t / v_t0)                        [N m]
//   C_Sp = (k_1 h_e,max / h_c)^k_e  k_2 h_c / l_h               (k_1 = 4/3, k_e = 1.5, k_2 = 2)
//   C_1  = 0.063 (h_e1 + h_e2) / h_e0 + 0.0128 (b / b_0)^3      (h_e0 = b_0 = 10 mm)
//   C_2  = (h_e1 + h_e2) / (80 h_e0) + 0.2
//   l_h  = 4 A_G / U_M                                           (hydraulic length of the housing)
//   P    = T_H omega_ref,  omega_ref = k_ref |omega|              (k_ref = 1: the immersed gear; u: its pinion)
//
// One rotary port `flange` on the immersed gear's shaft: the loss torque there is k_cal k_ref T_H tanh(w / w_eps)
// (k_cal = loss_scale, a calibration factor, 1 = as printed)
// (the reference-speed reading enters as k_ref, so P = T_H omega_ref exactly at speed; tanh regularises the
// Coulomb-like T_H(0) > 0 at standstill), and the whole loss tau w leaves through the heat port.
// h_e2 is the immersion depth of this gear (given, or from the oil volume and a sump geometry, sump_geometry.h),
// h_e1 that of its mating gear (default 0: not immersed), h_e,max = max(h_e1, h_e2).
// v_t = w tanh(w/w_eps) r_p is the pitch-line speed (even and smooth in w, exact at speed).
// The law as printed does not depend on the oil (no viscosity, no density), hence no lubricant parameters and
// no temperature dependence; the heat port only receives the heat.
// Validity: physics.md 6.1 gives no range; only a non-immersed gear is reported (Component::warn).
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "components/losses/sump_geometry.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

// Defaults: the eRAD2450 stage-2 wheel (physics.md 6.2 radii, erad2450.md b = 48 mm, 1.2 l); the housing
// dimensions and h_c are not published: documented plausible choices [R].
struct ChurningIsoTr14179Spec {
  double pitch_radius_m = 0.111090;  // r_p of the immersed gear (v_t = |w| r_p)
  double tip_radius_m = 0.113613;    // R_t, for a depth derived from a sump geometry
  double face_width_m = 0.048;       // b
  ImmersionSpec immersion = ImmersionSpec::given(0.020, 1.2e-3);
  double mating_gear_depth_m = 0.0;  // h_e1
  double contact_height_m = 0.113613;       // h_c: mesh contact point above the immersed gear's lowest point
  double housing_side_area_m2 = 0.06;       // A_G
  double housing_circumference_m = 1.0;     // U_M
  double omega_ref_ratio = 1.0;             // k_ref = omega_ref / omega of this gear
  double w_eps_rad_s = 0.1;
};

class ChurningIsoTr14179 final : public Element<ChurningIsoTr14179> {
 public:
  ChurningIsoTr14179(const ComponentContext& ctx, const ChurningIsoTr14179Spec& spec = {});
  std::string type_name() const override;

  RotaryPort flange;
  ThermalPort heat_port;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S w = v(flange);
    const S w_eps = v(w_eps_);
    const S R_t = v(R_t_);
    const S h_e2 = immersion_depth(v, imm_, R_t);
    const S h_e1 = v(h_e1_);
    const S h_max = value_of(h_e1) > value_of(h_e2) ? h_e1 : h_e2;
    const S h_c = v(h_c_);
    const S l_h = 4.0 * v(A_G_) / v(U_M_);
    const S C_Sp = pow(v(k1_) * h_max / h_c, v(ke_)) * v(k2_) * h_c / l_h;
    const S C_1 = v(c1_h_) * (h_e1 + h_e2) / v(h_e0_) + v(c1_b_) * pow(v(b_) / v(b0_), v(c1_exp_));
    const S C_2 = (h_e1 + h_e2) / (v(c2_div_) * v(h_e0_)) + v(c2_0_);
    const S v_t = w * tanh(w / w_eps) * v(r_p_);
    const S T_H = C_Sp * C_1 * exp(C_2 * v_t / v(v_t0_));
    const S tau = v(loss_scale_) * v(k_ref_) * T_H * tanh(w / w_eps);
    r.flow(flange) += tau;
    r.flow(heat_port) -= tau * w;
    if constexpr (std::is_same_v<S, double>) check_validity(geometric_immersion_depth(v, imm_, R_t), v(imm_.depth_floor));
  }

 private:
  void check_validity(double h_geo, double h_min) const;

  ParamRef r_p_, R_t_, b_, h_e1_, h_c_, A_G_, U_M_, k_ref_, w_eps_;
  ParamRef loss_scale_;  // calibration factor on the churning torque (1 = ISO/TR 14179-2 as printed)
  ParamRef k1_, ke_, k2_, c1_h_, c1_b_, c1_exp_, h_e0_, b0_, c2_div_, c2_0_, v_t0_;
  ImmersionParams imm_;
};

}  // namespace edrive
