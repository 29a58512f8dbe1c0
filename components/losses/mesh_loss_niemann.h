// Load-dependent gear mesh loss after Niemann / ISO/TR 14179-2 (what KISSsoft does; thesis eqs. 2.4, 2.6;
// physics.md 4.1, 4.3). Pure functions, SI in and out, templated on the scalar:
//
//   P_VZP = P_in mu_mZ H_V                                                                  [W]
//   mu_mZ = mu_0 (K_A (F_bt/b) / (v_SigmaC rho_redC))^0.2 eta^-0.05 X_R X_L                 CATALOGUE UNITS
//           F_bt/b [N/mm], v_SigmaC [m/s], rho_redC [mm] (normal section), eta [mPa s]
//   X_R   = c_XR (R_a / rho_redC)^0.25,  R_a [um], rho_redC [mm]                           [R] ISO/TR 13989
//   F_bt  = F_t / cos(alpha_wt) (transverse force on the base circle), v_SigmaC = 2 v_t sin(alpha_wt)
//
// Validity [R]: case-hardened steel gears in EHL/mixed lubrication. The expression diverges as v_SigmaC -> 0, so
// v_SigmaC is floored smoothly at v_min (default 0.5 m/s), and mu_mZ is capped smoothly at mu_max (0.2, thesis):
//   v' = (v^p + v_min^p)^(1/p),   mu' = mu / (1 + (mu/mu_max)^p)^(1/p),   p = 8 (smath::smooth_floor, smooth_cap),
// which differ from max()/min() by less than 1e-6 relative once v > 4.4 v_min and mu < 0.23 mu_max
// (relative deviation (v_min/v)^p/p and (mu/mu_max)^p/p).
#pragma once

#include "lib/dual.h"
#include "lib/scalar_math.h"

namespace edrive::niemann {

// Coefficients; defaults are physics.md 4.3's test-vector assumptions.
template <class S>
struct Coefficients {
  S mu_0 = 0.045;         // thesis eq. 2.6 (Niemann, KISSsoft); the Schlenk variant uses 0.048 with another X_R
  S K_A = 1.0;            // application factor
  S X_L = 1.0;            // lubricant factor: mineral 1.0, PAO 0.8, PAG 0.6...0.7 [R]
  S c_XR = 2.2;           // roughness factor coefficient X_R = c_XR (R_a/rho)^0.25 [R]
  S R_a_m = 0.5e-6;       // mean arithmetic roughness (R_a1 + R_a2)/2 [m]
  S mu_max = 0.2;         // cap of mu_mZ (thesis)
  S v_min_m_s = 0.5;      // floor of v_SigmaC [m/s]
};

// Roughness factor X_R (SI in: R_a [m], rho_redC [m]).
template <class S>
S roughness_factor(const S& c_XR, const S& R_a_m, const S& rho_redC_m) {
  using namespace smath;
  const S R_a_um = R_a_m * 1e6, rho_mm = rho_redC_m * 1e3;  // catalogue units
  return c_XR * pow(R_a_um / rho_mm, 0.25);
}

// Mean coefficient of friction mu_mZ (physics.md 4.3). SI in: F_bt [N] (> 0), b [m] common face width,
// v_SigmaC [m/s] (>= 0), rho_redC [m] normal section, eta [Pa s].
template <class S>
S mean_friction_coefficient(const S& F_bt_N, const S& b_m, const S& v_SigmaC_m_s, const S& rho_redC_m, const S& eta_Pa_s,
                            const Coefficients<S>& c) {
  using namespace smath;
  const S w_N_mm = c.K_A * F_bt_N / (b_m * 1e3);  // load per face width [N/mm]
  const S rho_mm = rho_redC_m * 1e3;
  const S eta_mPa_s = eta_Pa_s * 1e3;
  const S v = smooth_floor(v_SigmaC_m_s, c.v_min_m_s);
  const S mu = c.mu_0 * pow(w_N_mm / (v * rho_mm), 0.2) * pow(eta_mPa_s, -0.05) *
               roughness_factor(c.c_XR, c.R_a_m, rho_redC_m) * c.X_L;
  return smooth_cap(mu, c.mu_max);
}

// P_VZP = P_in mu_mZ H_V [W] (thesis eq. 2.4). The same relation with the driving torque in place of P_in gives the
// loss torque referred to the driving gear: T_loss = T_in mu_mZ H_V.
template <class S>
S mesh_power_loss(const S& P_in_W, const S& mu_mZ, const S& H_V) {
  return P_in_W * mu_mZ * H_V;
}

}  // namespace edrive::niemann
