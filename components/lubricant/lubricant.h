// Lubricant properties (physics.md 2): a property model that loss components embed and evaluate at the
// temperature of their own heat port, so the same component works on a bench at fixed oil temperature
// and inside a thermal network. Its parameters are declared in the using component (e.g.
// bench.gearbox.B12.oil.nu40), so calibration and sensitivities reach them.
//
//  - kinematic viscosity by Ubbelohde-Walther / ASTM D341 from two points (physics.md 2.1):
//      W(T) = log10(log10(nu + c)) = A - B log10(T_K), nu in mm2/s, c = 0.7 (ASTM D341; DIN 51563 uses 0.8)
//  - density linear in temperature: rho(T) = rho15 (1 - a_rho (T_C - 15))    (physics.md 2.2)
//  - dynamic viscosity eta [Pa s] = rho [kg/m3] * nu [mm2/s] * 1e-6
//  - pressure-viscosity coefficient alpha_p [1/Pa] (Barus), constant (physics.md 2.3)
// For a grease the viscosities are those of its base oil (Schaeffler HR1: M0 uses the base-oil viscosity).
//
// Validity (physics.md 2.1 [R]): the two-point fit is "best between and moderately around the two reference
// temperatures (say -10...150 degC)", i.e. the 40 and 100 degC measurements extrapolated by 50 K either side;
// the simplified ASTM D341 form holds for nu >= about 2 mm2/s. Outside either, every double evaluation warns
// (source "lubricant <name>", one warning for all components that use the same oil).
#pragma once

#include <string>
#include <type_traits>

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct LubricantSpec {
  std::string name;
  bool grease = false;           // viscosities are the base oil's
  double nu40_mm2_s = 32.0;      // kinematic viscosity at 40 degC
  double nu100_mm2_s = 6.3;      // kinematic viscosity at 100 degC
  double rho15_kg_m3 = 852.0;    // density at 15 degC
  double a_rho_per_K = 6.5e-4;   // linear density expansion coefficient
  double walther_c = 0.7;        // ASTM D341 constant
  double alpha_p_per_Pa = 2.4e-8;
};

// Handles of the lubricant parameters inside one component.
struct LubricantParams {
  ParamRef nu40, nu100, rho15, a_rho, c, alpha_p;
  bool grease = false;
  const Component* owner = nullptr;  // the component that evaluates it (its model's warning log)
  std::string source;                // "lubricant <name>": who the warnings come from
};

// Declares the lubricant's parameters in `c` under "<prefix>." (call from the component's constructor).
LubricantParams declare_lubricant(Component& c, const std::string& prefix, const LubricantSpec& spec);

namespace lubricant {

// Range of the viscosity fit (physics.md 2.1): the measurement temperatures 40 / 100 degC with 50 K of
// extrapolation either side ("say -10...150 degC"), and the lower viscosity limit of the simplified ASTM D341.
inline constexpr double kFitMinK = 263.15, kFitMaxK = 423.15;
inline constexpr double kMinViscosity_mm2_s = 2.0;

// Warns (as p.source, into p.owner's model log) when T_K or nu is outside the range above.
void check_range(const LubricantParams& p, double T_K, double nu_mm2_s);

// Kinematic viscosity [mm2/s] at T_K by the two-point Ubbelohde-Walther fit through (40 degC, nu40) and
// (100 degC, nu100).
template <class S>
S kinematic_viscosity_mm2_s(const S& T_K, const S& nu40, const S& nu100, const S& c) {
  using namespace smath;
  const double lt1 = std::log10(313.15), lt2 = std::log10(373.15);
  const S W1 = log10(log10(nu40 + c));
  const S W2 = log10(log10(nu100 + c));
  const S B = (W1 - W2) / (lt2 - lt1);
  const S A = W1 + B * lt1;
  return pow(10.0, pow(10.0, A - B * log10(T_K))) - c;
}

// Walther constants A, B of the two-point fit (for tests and documentation).
inline void walther_constants(double nu40, double nu100, double c, double& A, double& B) {
  const double lt1 = std::log10(313.15), lt2 = std::log10(373.15);
  const double W1 = std::log10(std::log10(nu40 + c)), W2 = std::log10(std::log10(nu100 + c));
  B = (W1 - W2) / (lt2 - lt1);
  A = W1 + B * lt1;
}

template <class S>
S density_kg_m3(const S& T_K, const S& rho15, const S& a_rho) {
  return rho15 * (1.0 - a_rho * (T_K - 288.15));
}

}  // namespace lubricant

// Lubricant state at one temperature, in SI.
template <class S>
struct LubricantState {
  S nu_mm2_s;   // kinematic viscosity [mm2/s] (catalogue unit)
  S nu_m2_s;    // kinematic viscosity [m2/s]
  S rho_kg_m3;  // density
  S eta_Pa_s;   // dynamic viscosity
  S alpha_p_per_Pa;
};

template <class S>
LubricantState<S> lubricant_at(const LocalView<S>& v, const LubricantParams& p, const S& T_K) {
  LubricantState<S> s;
  s.nu_mm2_s = lubricant::kinematic_viscosity_mm2_s(T_K, S(v(p.nu40)), S(v(p.nu100)), S(v(p.c)));
  s.nu_m2_s = s.nu_mm2_s * 1e-6;
  s.rho_kg_m3 = lubricant::density_kg_m3(T_K, S(v(p.rho15)), S(v(p.a_rho)));
  s.eta_Pa_s = s.rho_kg_m3 * s.nu_m2_s;
  s.alpha_p_per_Pa = v(p.alpha_p);
  if constexpr (std::is_same_v<S, double>) lubricant::check_range(p, T_K, s.nu_mm2_s);
  return s;
}

}  // namespace edrive
