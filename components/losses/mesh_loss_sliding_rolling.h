// Load-dependent gear mesh loss as sliding + rolling losses along the path of contact (Amesim style; thesis eqs.
// 2.7-2.16 with the corrections of physics.md 1 #2-#5; physics.md 5). Pure functions, SI, templated on the scalar.
//
// In the frame of the DRIVING gear d (driven gear n), with s the signed distance from the pitch point C along the
// line of action (s < 0 approach, s > 0 recess), s in [-g_f, g_r], g_f = length of approach (= g_a2 when the
// pinion drives; = g_a1 when the wheel drives, i.e. generator/coast mode), l = s + g_f in [0, L_a]:
//
//   P_g = (1/L_a) int F_N V_g f_g dl                        sliding                              (2.7)
//   P_r = (1/L_a) int F_r V_r dl                            rolling                              (2.11)
//   V_g = omega_d |s| (1 + z_d/z_n)                         (omega_d, not omega_n: physics.md 1 #4) (2.10)
//   V_r = omega_d (2 rho_dC + s (1 - z_d/z_n))              signed sum velocity, 2 rho_dC = 2 R_wd sin(alpha_wt)
//                                                           (physics.md 1 #5)                      (2.13)
//   f_g = c_BK log10(k_BK F_nu / (eta V_g V_r^2))           Benedict-Kelley, SI k_BK = 0.02966 (1 #3) (2.9)
//   e_h = X_eq c_DH (eta V_r/(2 E' X_eq))^0.7 (alpha_p E')^0.54 (F_nu/(E' X_eq))^-0.13  Dowson-Higginson (2.14)
//   E'  = 2 / ((1 - nu^2)/E + (1 - nu^2)/E)                 both gears of one steel              (2.15)
//   X_eq = rho_d(s) rho_n(s) / (rho_d(s) + rho_n(s)) / cos(beta_b),  rho_d = rho_dC + s, rho_n = rho_nC - s (2.16)
//   F_r = c_r e_h b_0 / cos(beta),  c_r = 9.0e7 N/m2        (physics.md 1 #2)                      (2.12)
//   F_nu = F_N cos(beta) / b_0 (load per contact length b_0/cos(beta), physics.md 5 assumption), b_0 = min(b1, b2)
//
// Swapping the driving role mirrors s and exchanges the gears, so V_g, V_r and X_eq are the same functions of
// the contact POSITION: for the same F_N and speeds both roles give the same path average (tested).
//
// The integrand has a kink at C (|s|, and V_g -> 0 there), so the path is split at C and each of the two
// segments is integrated by fixed Gauss-Legendre quadrature with kGaussPointsPerSegment = 8 points (16 points in
// all): 0.002 % from physics.md's 4000-point midpoint values (4 points: 0.03 %). No node lies on C.
//
// The results are returned as torques on the driving gear, T = P / omega_d, computed without dividing by the
// speed (V_g and V_r are omega_d times geometry), so a caller can regularise the speed at zero.
//
// Guards (physics.md 5, 11): the B-K logarithm is floored at 0 (argument >= 1) by a softplus of width f_width and
// capped at f_max by f / (1 + (f/f_max)^8)^(1/8); F_nu is floored at F_nu_min by (F^8 + F_min^8)^(1/8)
// (the film law diverges as F_nu^-0.13 at zero load). At the physics.md test vector the guards change nothing
// above 1e-7 relative.
#pragma once

#include <array>
#include <cmath>

#include "lib/dual.h"
#include "lib/scalar_math.h"

namespace edrive::sliding_rolling {

inline constexpr int kGaussPointsPerSegment = 8;

struct GaussNode {
  double x = 0.0;  // node on [-1, 1]
  double w = 0.0;  // weight
};

// Gauss-Legendre rule on [-1, 1] by Newton iteration on P_N (computed once).
template <int N>
const std::array<GaussNode, N>& gauss_legendre() {
  static const std::array<GaussNode, N> rule = [] {
    std::array<GaussNode, N> r{};
    constexpr double pi = 3.14159265358979323846;
    for (int i = 0; i < N; ++i) {
      double x = std::cos(pi * (i + 0.75) / (N + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-15) break;
      }
      r[static_cast<std::size_t>(i)] = {x, 2.0 / ((1.0 - x * x) * dp * dp)};
    }
    return r;
  }();
  return rule;
}

template <class S>
struct Coefficients {
  S c_BK = 0.0127;          // Benedict-Kelley coefficient
  S k_BK = 0.02966;         // Benedict-Kelley SI constant [m2/s2] (F_nu N/m, eta Pa s, V m/s; physics.md 1 #3)
  S f_max = 0.2;            // cap of f_g (physics.md 5)
  S f_width = 1e-4;         // softplus width of the f_g >= 0 guard
  S E_Pa = 210e9;           // Young's modulus of both gears (steel)
  S nu_Poisson = 0.3;       // Poisson's ratio of both gears
  S c_DH = 2.65;            // Dowson-Higginson minimum-film coefficient
  S c_r_N_m2 = 9.0e7;       // rolling-force coefficient (physics.md 1 #2; 9.1e7 not excluded)
  S F_nu_min_N_m = 1.0e3;   // floor of F_nu (zero-load regularisation)
};

// A mesh seen from its driving gear.
template <class S>
struct DrivingMesh {
  S F_N;              // normal tooth force [N] (>= 0), from the driving torque
  S omega_d;          // speed of the driving gear [rad/s] (> 0)
  double z_ratio = 1; // z_d / z_n
  S rho_dC, rho_nC;   // transverse radii of curvature at C of the driving / driven flank [m]
  S g_f, g_r;         // lengths of approach / recess [m]
  S beta, beta_b;     // helix angle, base helix angle [rad]
  S b_0;              // effective face width [m]
  S eta_Pa_s;         // dynamic viscosity
  S alpha_p_per_Pa;   // pressure-viscosity coefficient
};

template <class S>
struct MeshLoss {
  S T_sliding;  // sliding loss torque on the driving gear [N m]; P_g = T_sliding omega_d
  S T_rolling;  // rolling loss torque on the driving gear [N m]; P_r = T_rolling omega_d
};

// Benedict-Kelley sliding friction coefficient (2.9), guarded to [0, f_max]. F_nu [N/m], eta [Pa s], V [m/s] > 0.
template <class S>
S benedict_kelley(const S& F_nu_N_m, const S& eta_Pa_s, const S& V_g, const S& V_r, const Coefficients<S>& c) {
  using namespace smath;
  const S f = c.c_BK * log10(c.k_BK * F_nu_N_m / (eta_Pa_s * V_g * V_r * V_r));
  return smooth_cap(scaled_softplus(f, c.f_width), c.f_max);
}

// E' (2.15) for two bodies of the same material.
template <class S>
S effective_modulus(const S& E_Pa, const S& nu_Poisson) {
  return E_Pa / (1.0 - nu_Poisson * nu_Poisson);
}

// Dowson-Higginson minimum film thickness of a line contact (2.14) [m]. V_r is the SUM velocity (> 0).
template <class S>
S film_thickness(const S& X_eq_m, const S& eta_Pa_s, const S& V_r, const S& E_eq_Pa, const S& alpha_p_per_Pa,
                 const S& F_nu_N_m, const S& c_DH) {
  using namespace smath;
  return X_eq_m * c_DH * pow(eta_Pa_s * V_r / (2.0 * E_eq_Pa * X_eq_m), 0.7) * pow(alpha_p_per_Pa * E_eq_Pa, 0.54) *
         pow(F_nu_N_m / (E_eq_Pa * X_eq_m), -0.13);
}

// Hydrodynamic rolling force (2.12) [N].
template <class S>
S rolling_force(const S& e_h_m, const S& b_0_m, const S& beta, const S& c_r_N_m2) {
  using namespace smath;
  return c_r_N_m2 * e_h_m * b_0_m / cos(beta);
}

// Load per unit contact length F_nu = F_N cos(beta) / b_0 [N/m], before the zero-load floor.
template <class S>
S load_per_contact_length(const DrivingMesh<S>& m) {
  using namespace smath;
  return m.F_N * cos(m.beta) / m.b_0;
}

// The contact at position s (from C, in the driving gear's frame).
template <class S>
struct ContactPoint {
  S V_g, V_r;  // sliding and sum velocity [m/s]
  S X_eq;      // reduced radius of curvature, normal section [m]
  S f_g;       // Benedict-Kelley coefficient
  S e_h;       // film thickness [m]
  S F_r;       // rolling force [N]
};

template <class S>
ContactPoint<S> contact_point(const DrivingMesh<S>& m, const S& s, const Coefficients<S>& c) {
  using namespace smath;
  ContactPoint<S> p;
  const S F_nu = smooth_floor(load_per_contact_length(m), c.F_nu_min_N_m);
  const S E_eq = effective_modulus(c.E_Pa, c.nu_Poisson);
  p.V_g = m.omega_d * abs(s) * (1.0 + m.z_ratio);
  p.V_r = m.omega_d * (2.0 * m.rho_dC + s * (1.0 - m.z_ratio));
  const S rho_d = m.rho_dC + s, rho_n = m.rho_nC - s;
  p.X_eq = rho_d * rho_n / (rho_d + rho_n) / cos(m.beta_b);
  p.f_g = benedict_kelley(F_nu, m.eta_Pa_s, p.V_g, p.V_r, c);
  p.e_h = film_thickness(p.X_eq, m.eta_Pa_s, p.V_r, E_eq, m.alpha_p_per_Pa, F_nu, c.c_DH);
  p.F_r = rolling_force(p.e_h, m.b_0, m.beta, c.c_r_N_m2);
  return p;
}

// Path averages (2.7), (2.11) as torques on the driving gear.
template <class S>
MeshLoss<S> mesh_loss(const DrivingMesh<S>& m, const Coefficients<S>& c) {
  using namespace smath;
  const auto& rule = gauss_legendre<kGaussPointsPerSegment>();
  const S F_nu = smooth_floor(load_per_contact_length(m), c.F_nu_min_N_m);
  const S E_eq = effective_modulus(c.E_Pa, c.nu_Poisson);
  const S sliding_gain = m.F_N * (1.0 + m.z_ratio);  // F_N V_g / (omega_d |s|)
  const S inv_cos_beta_b = 1.0 / cos(m.beta_b);
  S T_g = 0.0, T_r = 0.0;
  // Approach [-g_f, 0] and recess [0, g_r]: s = half (x - 1) and half (x + 1) with the segment half-lengths.
  const S half[2] = {0.5 * m.g_f, 0.5 * m.g_r};
  for (int seg = 0; seg < 2; ++seg) {
    const double side = seg == 0 ? -1.0 : 1.0;
    for (const auto& q : rule) {
      const S s = half[seg] * (q.x + side);
      const S W = half[seg] * q.w;
      const S abs_s = side * s;  // s has the sign of the side at every node
      const S r_hat = 2.0 * m.rho_dC + s * (1.0 - m.z_ratio);  // V_r / omega_d
      const S V_g = m.omega_d * abs_s * (1.0 + m.z_ratio);
      const S V_r = m.omega_d * r_hat;
      const S rho_d = m.rho_dC + s, rho_n = m.rho_nC - s;
      const S X_eq = rho_d * rho_n / (rho_d + rho_n) * inv_cos_beta_b;
      const S f_g = benedict_kelley(F_nu, m.eta_Pa_s, V_g, V_r, c);
      const S e_h = film_thickness(X_eq, m.eta_Pa_s, V_r, E_eq, m.alpha_p_per_Pa, F_nu, c.c_DH);
      T_g += W * sliding_gain * abs_s * f_g;
      T_r += W * rolling_force(e_h, m.b_0, m.beta, c.c_r_N_m2) * r_hat;
    }
  }
  const S L_a = m.g_f + m.g_r;
  return {T_g / L_a, T_r / L_a};
}

}  // namespace edrive::sliding_rolling
