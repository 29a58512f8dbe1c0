// External helical gear pair with load-dependent mesh loss (docs/components/gear_pair.md).
//
// Kinematics: w_a = u w_b, u = z2/z1 (flange_a = pinion, flange_b = wheel). As in IdealGear the constraint is a
// kinematic cluster (one speed unknown), not an equation; the pair owns one algebraic unknown, the pinion torque
// tau_a (torque the pinion shaft applies to the pinion, i.e. the through variable at flange_a).
//
// Torque balance with a loss torque T_loss referred to the pinion (sign of w_a, opposes rotation):
//   flange_a:  tau_a
//   flange_b:  tau_b = u (T_loss - tau_a)            =>  tau_a w_a + tau_b w_b = T_loss w_a = P_loss >= 0
//   heat port: -T_loss w_a = -(tau_a w_a + tau_b w_b)  (exactly the mechanical power absorbed)
//   T_loss = T_L(T_drive, |w_a|, T_oil) tanh(w_a / w_eps)
// T_L is the loss law written as a torque (P/omega) so nothing is divided by the speed:
//   Niemann / ISO/TR 14179-2 (physics.md 4):  T_L = T_drive mu_mZ H_V
//   sliding + rolling (physics.md 5):         T_L = (P_g + P_r) / omega_1
// The tooth load comes from the DRIVING torque referred to the pinion, T_drive: motor (power enters at the
// pinion, tau_a w_a > 0) T_drive = |tau_a|; generator/coast (power enters at the wheel) T_drive = |tau_b|/u =
// |tau_a| + T_L(T_drive), solved by one fixed-point step from |tau_a| (relative error ~ (mu H_V)^2 ~ 4e-5).
// The two are blended by lambda_gen = (1 - tanh(tau_a w_a / P_eps))/2:
//   T_drive = |tau_a| + lambda_gen T_L(|tau_a|)
// Sliding + rolling evaluates the path in the driving gear's frame (g_f = g_a2 motor, g_a1 generator), blended by
// lambda_gen (both frames give the same path average for the same load; the blend keeps even the rounding smooth).
//
// Mesh forces (6 signal outputs, N), each in its own gear's frame (axis z_i = positive rotation direction of
// flange i by the right-hand rule; for an external pair z_2 = -z_1 physically):
//   F_t1 = tau_a / r_w1, F_t2 = tau_b / r_w2      tangential, positive when opposing the gear's positive rotation
//   F_ri = |F_ti| tan(alpha_wt)                   radial, positive towards the gear's own axis (separating)
//   F_ai = h_i F_ti tan(beta_w)                   axial along z_i, h = +1 right hand, -1 left hand (h_2 = -h_1)
// with tan(beta_w) = tan(beta_b)/cos(alpha_wt) (helix angle at the working pitch circle).
#pragma once

#include <string>
#include <type_traits>

#include "components/losses/helical_gear_geometry.h"
#include "components/losses/mesh_loss_niemann.h"
#include "components/losses/mesh_loss_sliding_rolling.h"
#include "components/lubricant/lubricant.h"
#include "components/lubricant/lubricant_presets.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

enum class MeshLossMethod {
  Niemann,         // P = P_in mu_mZ H_V (ISO/TR 14179-2, KISSsoft; physics.md 4)
  SlidingRolling,  // Benedict-Kelley sliding + EHL rolling along the path of contact (Amesim; physics.md 5)
};

std::string to_string(MeshLossMethod method);

struct GearPairOptions {
  gear::GearLossFactorForm H_V_form = gear::GearLossFactorForm::RigidSharing;  // Niemann only
  LubricantSpec lubricant = lubricants::bot350m3();
  niemann::Coefficients<double> niemann{};
  sliding_rolling::Coefficients<double> sliding_rolling{};
  double w_eps_rad_s = 0.1;     // smooth sign of the loss torque, tanh(w/w_eps)
  double T_eps_N_m = 0.01;      // smooth |tau| = tau tanh(tau/T_eps); zero-load floor of F_bt in mu_mZ
  double P_eps_W = 1.0;         // width of the motor/generator blend in tau_a w_a
  double T_oil_min_K = 233.15;  // the lubricant is evaluated at the heat-port temperature clamped smoothly
  double T_oil_max_K = 423.15;  //   into [T_oil_min, T_oil_max] (-40...150 degC; physics.md 2.1 validity)
  double T_oil_width_K = 1.0;   //   with this softplus width
};

class GearPair final : public Element<GearPair> {
 public:
  GearPair(const ComponentContext& ctx, const gear::HelicalGearPairSpec& spec,
           MeshLossMethod method = MeshLossMethod::Niemann, const GearPairOptions& options = {});
  std::string type_name() const override;

  double ratio() const { return u_; }
  MeshLossMethod method() const { return method_; }
  gear::GearLossFactorForm H_V_form() const { return hv_form_; }
  // Geometry at the current parameter values.
  gear::HelicalGearPairGeometry<double> geometry() const;

  RotaryPort flange_a;   // pinion
  RotaryPort flange_b;   // wheel
  ThermalPort heat_port; // optional; its temperature sets the lubricant properties
  VarRef tau_a;          // pinion torque [N m]
  SignalOutput F_t1, F_r1, F_a1;  // mesh forces on the pinion [N]
  SignalOutput F_t2, F_r2, F_a2;  // mesh forces on the wheel [N]

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const auto g = gear::helical_gear_geometry(geometry_input(v));
    const S w_a = v(flange_a);
    const S tau = v(tau_a);
    const S w_eps = v(w_eps_), T_eps = v(T_eps_);
    const auto oil = lubricant_at(v, oil_, oil_temperature(v));
    const S w_mag = sqrt(w_a * w_a + w_eps * w_eps);  // smooth |w_a| > 0 for the loss laws
    const S tau_mag = tau * tanh(tau / T_eps);          // smooth |tau_a|
    const S lambda_gen = 0.5 * (1.0 - tanh(tau * w_a / v(P_eps_)));
    S T_drive = tau_mag;
    // loss_scale: calibration factor on the load-dependent mesh loss (1 = the loss law as published); the
    // diagnosis effects (diagnosis.md catalogue, 0 = nominal): mesh_mu_scale P (1 + b), mesh_mu_visc_law
    // P (nu/nu_ref)^-b, mesh_mu_speed_law P (w/w_ref)^b.
    const S scale = v(loss_scale_) * (1.0 + v(fx_mu_scale_)) * pow(oil.nu_mm2_s / v(fx_nu_ref_), -v(fx_mu_visc_)) *
                    pow(w_mag / v(fx_w_ref_), v(fx_mu_speed_));
    if (value_of(lambda_gen) != 0.0)  // (lambda_gen == 0 exactly also has zero derivative)
      T_drive = tau_mag + lambda_gen * scale * loss_torque(v, g, oil, tau_mag, w_mag, lambda_gen);
    const S T_loss = scale * loss_torque(v, g, oil, T_drive, w_mag, lambda_gen) * tanh(w_a / w_eps);
    // mesh_rolling_film (diagnosis.md): an EHL rolling loss beta c (nu w)^0.7 b [W], as a torque on the pinion.
    const S T_film = v(fx_film_) * v(fx_c_film_) * pow(oil.nu_mm2_s * w_mag, 0.7) * g.b / w_mag * tanh(w_a / w_eps);
    const S tau_b = u_ * (T_loss + T_film - tau);
    r.flow(flange_a) += tau;
    r.flow(flange_b) += tau_b;
    // P_loss = tau_a w_a + tau_b w_b = T_loss w_a (w_a = u w_b), written without the cancellation of the two
    // ~P_in terms so the heat row carries no rounding noise of the transmitted power.
    r.flow(heat_port) -= (T_loss + T_film) * w_a;

    // Mesh forces from the transmitted torques (sign convention in the header comment).
    const S F_eps = T_eps / g.r_w1;
    const S tan_alpha_wt = tan(g.alpha_wt), tan_beta_w = tan(g.beta_w);
    const S Ft1 = tau / g.r_w1, Ft2 = tau_b / g.r_w2;
    r.output(F_t1, Ft1);
    r.output(F_r1, Ft1 * tanh(Ft1 / F_eps) * tan_alpha_wt);
    r.output(F_a1, h1_ * Ft1 * tan_beta_w);
    r.output(F_t2, Ft2);
    r.output(F_r2, Ft2 * tanh(Ft2 / F_eps) * tan_alpha_wt);
    r.output(F_a2, -h1_ * Ft2 * tan_beta_w);
    if constexpr (std::is_same_v<S, double>) check_validity(v, g, w_a);
  }

  // Loss torque magnitude referred to the pinion [N m] for a driving torque T_drive (referred to the pinion), a
  // pinion speed w_mag > 0 and the generator weight lambda_gen (0: pinion drives, 1: wheel drives).
  template <class S>
  S loss_torque(const LocalView<S>& v, const gear::HelicalGearPairGeometry<S>& g, const LubricantState<S>& oil,
                const S& T_drive, const S& w_mag, const S& lambda_gen) const {
    using namespace smath;
    const S F_bt = T_drive / g.r_b1;  // F_t / cos(alpha_wt), transverse force on the base circle (physics.md 4.3)
    if (method_ == MeshLossMethod::Niemann) {  // symmetric in the driving role (H_V symmetric in eps_1, eps_2)
      const S F_eps = v(T_eps_) / g.r_b1;
      const S F_reg = sqrt(F_bt * F_bt + F_eps * F_eps);  // mu ~ F^0.2 has an infinite slope at zero load
      const S v_Sigma = 2.0 * w_mag * g.rho_1C;             // 2 v_t sin(alpha_wt)
      const S mu = niemann::mean_friction_coefficient(F_reg, g.b, v_Sigma, g.rho_redC_n, oil.eta_Pa_s,
                                                      niemann_coefficients(v));
      return T_drive * mu * gear::gear_loss_factor(hv_form_, g);
    }
    // Sliding + rolling in the driving gear's frame, blended over the motor/generator band (outside it one weight is
    // exactly 0 and that frame is skipped; both frames give the same value, see mesh_loss_sliding_rolling.h).
    const S lambda_mot = 1.0 - lambda_gen;
    if (value_of(lambda_gen) == 0.0) return sliding_rolling_torque(v, g, oil, F_bt, w_mag, false);
    if (value_of(lambda_mot) == 0.0) return sliding_rolling_torque(v, g, oil, F_bt, w_mag, true);
    return lambda_mot * sliding_rolling_torque(v, g, oil, F_bt, w_mag, false) +
           lambda_gen * sliding_rolling_torque(v, g, oil, F_bt, w_mag, true);
  }

  // Sliding + rolling loss torque referred to the pinion with the pinion (motor: g_f = g_a2) or the wheel
  // (generator/coast: g_f = g_a1) driving.
  template <class S>
  S sliding_rolling_torque(const LocalView<S>& v, const gear::HelicalGearPairGeometry<S>& g, const LubricantState<S>& oil,
                           const S& F_bt, const S& w_mag, bool wheel_drives) const {
    using namespace smath;
    sliding_rolling::DrivingMesh<S> m;
    m.F_N = F_bt / cos(g.beta_b);  // = F_t,ref / (cos(alpha_n) cos(beta)), thesis eq. 2.8
    m.beta = g.beta;
    m.beta_b = g.beta_b;
    m.b_0 = g.b;
    m.eta_Pa_s = oil.eta_Pa_s;
    m.alpha_p_per_Pa = oil.alpha_p_per_Pa;
    if (!wheel_drives) {  // the pinion drives: approach on the wheel's addendum
      m.omega_d = w_mag;
      m.z_ratio = 1.0 / u_;
      m.rho_dC = g.rho_1C;
      m.rho_nC = g.rho_2C;
      m.g_f = g.g_a2;
      m.g_r = g.g_a1;
      const auto L = sliding_rolling::mesh_loss(m, sliding_rolling_coefficients(v));
      return L.T_sliding + L.T_rolling;
    }
    // the wheel drives (g_f = g_a1); its loss torque referred to the pinion is T / u
    m.omega_d = w_mag / u_;
    m.z_ratio = u_;
    m.rho_dC = g.rho_2C;
    m.rho_nC = g.rho_1C;
    m.g_f = g.g_a1;
    m.g_r = g.g_a2;
    const auto L = sliding_rolling::mesh_loss(m, sliding_rolling_coefficients(v));
    return (L.T_sliding + L.T_rolling) / u_;
  }

  // The geometry parameters (mm, deg) in SI.
  template <class S>
  gear::HelicalGearPairInput<S> geometry_input(const LocalView<S>& v) const {
    constexpr double mm = 1e-3, deg = 3.14159265358979323846 / 180.0;
    return {z1_, z2_, v(m_n_) * mm, v(alpha_n_) * deg, v(beta_) * deg, v(b1_) * mm, v(b2_) * mm, v(d_a1_) * mm,
            v(d_a2_) * mm, v(a_) * mm};
  }

  // Heat-port temperature clamped smoothly into [T_oil_min, T_oil_max] for the property laws (keeps them finite
  // for any state; identical to T inside the range).
  template <class S>
  S oil_temperature(const LocalView<S>& v) const {
    const S w = v(T_width_);
    const S T_lo = v(T_min_) + smath::scaled_softplus(S(v(heat_port) - v(T_min_)), w);
    return v(T_max_) - smath::scaled_softplus(S(v(T_max_) - T_lo), w);
  }

 private:
  // Warnings where the stated validity of a law does not hold (double evaluations only; gear_pair.cpp).
  void check_validity(const LocalView<double>& v, const gear::HelicalGearPairGeometry<double>& g, double w_a) const;

  ParamRef loss_scale_;
  ParamRef fx_mu_scale_, fx_mu_visc_, fx_mu_speed_, fx_film_, fx_nu_ref_, fx_w_ref_, fx_c_film_;  // diagnosis effects
  template <class S>
  niemann::Coefficients<S> niemann_coefficients(const LocalView<S>& v) const {
    return {v(n_mu_0_), v(n_K_A_), v(n_X_L_), v(n_c_XR_), S(v(n_R_a_) * 1e-6), v(n_mu_max_), v(n_v_min_)};  // R_a um -> m
  }
  template <class S>
  sliding_rolling::Coefficients<S> sliding_rolling_coefficients(const LocalView<S>& v) const {
    return {v(s_c_BK_), v(s_k_BK_), v(s_f_max_), v(s_f_width_), v(s_E_), v(s_nu_), v(s_c_DH_), v(s_c_r_), v(s_F_nu_min_)};
  }

  double z1_, z2_, u_, h1_;
  MeshLossMethod method_;
  gear::GearLossFactorForm hv_form_;
  ParamRef m_n_, alpha_n_, beta_, b1_, b2_, d_a1_, d_a2_, a_;
  ParamRef n_mu_0_, n_K_A_, n_X_L_, n_c_XR_, n_R_a_, n_mu_max_, n_v_min_;
  ParamRef s_c_BK_, s_k_BK_, s_f_max_, s_f_width_, s_E_, s_nu_, s_c_DH_, s_c_r_, s_F_nu_min_;
  ParamRef w_eps_, T_eps_, P_eps_, T_min_, T_max_, T_width_;
  LubricantParams oil_;
};

}  // namespace edrive
