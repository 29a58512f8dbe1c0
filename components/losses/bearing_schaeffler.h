// Rolling bearing friction after Schaeffler / Palmgren (physics.md 7.1-7.3, Schaeffler HR1 2006 pp. 56-61):
//
//   M = M_0 + M_1                                                [N mm, catalogue units]
//   M_0 = f_0 max(nu n, 160^1.5)^(2/3) d_M^3 1e-7                 (continuous form of eq. 2.34, see below)
//   M_1 = f_1 P_1 d_M  (ball, tapered),  f_1 F_r d_M (cylindrical roller)                 (eqs. 2.35/2.36)
//   T_loss = M 1e-3 tanh(w / w_eps)  [N m] on the flange,  P_loss = T_loss w  [W] out of the heat port
//
// with n = |w| in rpm (smooth |w| = w tanh(w/w_eps)), nu the kinematic viscosity [mm2/s] of the lubricant at
// the heat-port temperature (a grease's base oil, physics.md 7.1), d_M = (d + D)/2 [mm], F_r, F_a the radial
// and axial load magnitudes [N] (smooth |F| = F tanh(F/F_eps)) read from the `load` signals, P_1 per bearing
// type from bearing_geometry.h. The outer ring sits on the housing (implicit, like Modelica's
// useSupport = false): the bearing is a loss on one shaft flange.
//
// Smoothing choices (docs/components/bearing_schaeffler.md):
//  - nu n switch: max((nu n)^(2/3), 160) instead of the two catalogue branches, i.e. exact below nu n = 2000 and
//    above 2023.9, up to 0.8 % high in between; the max is smoothed with width nu_n_eps (default 20 mm2/s rpm,
//    +0.33 % at the corner, < 2e-6 relative at the eRAD2450 operating points).
//  - P_1 and P_0 max() rules are smooth maxima of width F_eps (default 1 N: +0.5 N at the switch).
#pragma once

#include "components/losses/bearing_geometry.h"
#include "components/lubricant/lubricant.h"
#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

// Data of one bearing (SI; catalogue coefficients as printed). Defaults: FAG 6308 in oil (erad2450.md B12,
// physics.md 7.2(a): f_0 = 2.3 oil bath, z = 0.0009 for the 63 series).
struct BearingSchaefflerSpec {
  double d_bore_m = 0.040;        // bore diameter d
  double D_outer_m = 0.090;       // outside diameter D
  double C0_N = 25000.0;          // basic static load rating (deep groove ball bearings: f_1 law)
  double f0 = 2.3;                // speed/lubrication factor f_0 (physics.md 7.2)
  double f1 = 0.0009;             // load factor f_1; deep groove ball: coefficient z of f_1 = z (P_0/C_0)^0.5
  double Y = 1.48;                // tapered roller bearing factor Y (32011-X: 1.48, physics.md 7.1)
  double w_eps_rad_s = 0.1;       // zero-speed regularisation width (physics.md 0)
  double F_eps_N = 1.0;           // smoothing width of |F| and of the P_1/P_0 max() rules
  double low_speed_term = 160.0;  // catalogue substitute for (nu n)^(2/3) below nu n = 2000 (eq. 2.34)
  double nu_n_eps = 20.0;         // smoothing width of the nu n floor [mm2/s rpm]
  double T_min_K = 233.15;        // the viscosity is evaluated at max(T, T_min) (keeps the Walther law finite)
};

class BearingSchaeffler final : public Element<BearingSchaeffler> {
 public:
  BearingSchaeffler(const ComponentContext& ctx, BearingType type, const BearingSchaefflerSpec& spec,
                    const LubricantSpec& lubricant);
  std::string type_name() const override;
  BearingType bearing_type() const { return type_; }

  RotaryPort flange;     // the shaft (inner ring)
  LoadInput load;        // load.radial, load.axial [N]; sign irrelevant (magnitudes)
  ThermalPort heat_port; // optional; its temperature sets the lubricant viscosity
  // Optional temperature probe of the housing bore the outer ring sits in (no heat flows through it): the
  // preload effect responds to the shaft-housing temperature difference. Unconnected, or joined to the heat
  // port's node (as on an isothermal bench), the difference is zero.
  ThermalPort housing_port;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S w = v(flange);
    const S sgn = tanh(w / v(w_eps_));  // smooth sign of w
    const S n_rpm = bearing::rpm_from_rad_s(S(w * sgn));  // smooth |w| in rpm

    // Viscosity at the heat-port temperature; the guard T >= T_min keeps the Walther law finite for any state.
    const S T = v(heat_port);
    const S T_eval = value_of(T) >= value_of(v(T_min_)) ? T : v(T_min_);
    const S nu = lubricant_at(v, lube_, T_eval).nu_mm2_s;

    const S dM_mm = bearing::mean_diameter_mm(v(d_), v(D_)) * 1e3;
    // Diagnosis effects (0 = nominal): bearing_f0_scale M0 (1 + b), bearing_f0_visc_law M0 (nu n / ref)^b,
    // bearing_f1_scale M1 (1 + b), bearing_preload_temp: axial preload change b F_ref (T - T_ref)/40 K (tapered).
    const S M0 = bearing::M0_Nmm(v(f0_), nu, n_rpm, dM_mm, v(low_speed_term_), v(nu_n_eps_)) * (1.0 + v(fx_f0_)) *
                 pow((nu * n_rpm + v(nu_n_eps_)) / v(fx_nun_ref_), v(fx_f0_visc_));

    const S F_eps = v(F_eps_);
    const S F_r = v(load.radial) * tanh(v(load.radial) / F_eps);
    // Preload change from the radial thermal interference of the rings (steel shaft, aluminium housing):
    //   dr = r_i a_s (T_s - T_ref) - r_o a_h (T_h - T_ref) = (r_i a_s - r_o a_h) [(T_s - T_ref) + gamma (T_s - T_h)],
    //   gamma = r_o a_h / (r_i a_s - r_o a_h)   (-1.44 for 55 x 90 mm rings; T_s = heat port, T_h = housing port)
    // so on an isothermal bench the effect is b F_ref (T - T_ref)/40 K and in a warm-up it also sees T_s - T_h.
    const S ria = 0.5 * v(d_) * v(fx_alpha_s_), roa = 0.5 * v(D_) * v(fx_alpha_h_);
    const S gamma = roa / (ria - roa);
    const S dT_pre = (T_eval - v(fx_T_ref_)) + gamma * (T - S(v(housing_port)));
    const S F_ax = v(load.axial) + v(fx_preload_) * v(fx_F_ref_) * dT_pre / 40.0;
    const S F_a = F_ax * tanh(F_ax / F_eps);
    const S C0 = type_ == BearingType::DeepGrooveBall ? v(C0_) : S(1.0);
    const S Y = (type_ == BearingType::TaperedRoller || type_ == BearingType::TaperedRollerPair) ? v(Y_) : S(0.0);
    const S M1 = bearing::M1_Nmm(type_, v(f1_), F_r, F_a, dM_mm, C0, Y, F_eps);

    const S T_loss = v(loss_scale_) * (M0 + M1 * (1.0 + v(fx_f1_))) * 1e-3 * sgn;  // N mm -> N m, opposes rotation
    r.flow(flange) += T_loss;
    r.flow(heat_port) -= T_loss * w;  // exactly the mechanical power absorbed
  }

 private:
  ParamRef loss_scale_;  // calibration factor on the whole friction torque (1 = catalogue model)
  ParamRef fx_f0_, fx_f0_visc_, fx_f1_, fx_preload_, fx_nun_ref_, fx_F_ref_, fx_T_ref_;  // diagnosis effects
  ParamRef fx_alpha_s_, fx_alpha_h_;  // thermal expansion coefficients of the shaft and the housing (preload effect)
  BearingType type_;
  ParamRef d_, D_, C0_, f0_, f1_, Y_, w_eps_, F_eps_, low_speed_term_, nu_n_eps_, T_min_;
  LubricantParams lube_;
};

}  // namespace edrive
