// Immersion depth h_e of a dipping gear, either given directly or derived from the oil volume V_oil in a
// documented sump geometry (erad2450.md: "derive it from the fill volume and a documented sump geometry, or
// make it a named parameter"). Used by the churning components (physics.md 6.1-6.3).
//
// Geometries (all lengths SI, the wheel axis horizontal, the oil surface flat at rest):
//  - RectangularSump: a flat-bottomed box of horizontal length L (in the wheel plane) and axial width W whose
//    floor lies H below the wheel axis. Oil height above the floor z = V_oil / (L W); the lowest point of the
//    wheel's tip circle (radius R_t) is H - R_t above the floor, so  h_e = z - (H - R_t).
//  - CylindricalSump: a horizontal cylindrical housing segment of radius R_h and axial length L_h whose axis
//    lies e below the wheel axis (e = 0: coaxial shell). The oil fills the circular segment of height z above
//    the housing's lowest point:  V_oil = L_h A_seg(R_h, z),  A_seg(R, z) = R^2 acos(1 - z/R) - (R - z) sqrt(2 R z - z^2),
//    solved for z (bisection on the value, then one Newton step on the scalar type so derivatives with
//    respect to V_oil, R_h, L_h are exact by the implicit-function theorem);  h_e = z - (e + R_h - R_t).
// Limitation: the oil displaced by the gear itself and by other parts is neglected (the level would rise a
// little), and the oil held up on walls and in circulation at speed is not subtracted.
//
// Numerical guards: the correlations need h_e > 0, so the depth used is a smooth floor of the geometric one at
// h_min (smath::softplus_floor of width h_min; exact to double precision once h_e > ~40 h_min).
#pragma once

#include <cmath>
#include <string>

#include "lib/component.h"
#include "lib/dual.h"
#include "lib/scalar_math.h"

namespace edrive {

namespace sump {

// C2 step 0 -> 1 for t from 0 to 1 (6t^5 - 15t^4 + 10t^3), exactly 0 / 1 outside.
template <class S>
S smoothstep5(const S& t) {
  if (value_of(t) <= 0.0) return S(0.0);
  if (value_of(t) >= 1.0) return S(1.0);
  return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
}

// Circular segment of a circle of radius R cut at height h above its lowest point: area [m2].
template <class S, class T>
S segment_area(const S& R, const T& h) {
  using namespace smath;
  const double x = value_of(h) / value_of(R);
  if (x <= 0.0) return S(0.0) * R;
  if (x >= 2.0) return 3.14159265358979323846 * R * R;
  return R * R * acos(1.0 - h / R) - (R - h) * sqrt(2.0 * R * h - h * h);
}

// Chord length at height h (= d A_seg / d h).
template <class S, class T>
S segment_chord(const S& R, const T& h) {
  using namespace smath;
  const double x = value_of(h) / value_of(R);
  if (x <= 0.0 || x >= 2.0) return S(0.0) * R;
  return 2.0 * sqrt(2.0 * R * h - h * h);
}

// Oil height z above the lowest point of a horizontal cylinder (radius R_h, length L_h) holding V_oil.
// Saturates at 2 R_h when the cylinder is full.
template <class S>
S cylinder_fill_height(const S& V_oil, const S& R_h, const S& L_h) {
  const double R = value_of(R_h), A = value_of(V_oil) / value_of(L_h);
  if (A <= 0.0) return S(0.0) * V_oil;
  if (A >= 3.14159265358979323846 * R * R) return 2.0 * R_h;
  double lo = 0.0, hi = 2.0 * R;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * R; ++i) {  // A_seg is monotonic in z: bisection is robust
    const double mid = 0.5 * (lo + hi);
    (segment_area(R, mid) < A ? lo : hi) = mid;
  }
  const double z0 = 0.5 * (lo + hi);
  const S chord = segment_chord(R_h, z0);
  if (value_of(chord) <= 0.0) return S(z0) + 0.0 * V_oil;
  // One Newton step on S: value stays z0 (to rounding), derivatives follow dz = (dV/L_h - dA|z) / chord.
  return z0 + (V_oil / L_h - segment_area(R_h, z0)) / chord;
}

}  // namespace sump

struct RectangularSump {
  double length_m = 0.30;              // horizontal length in the wheel plane
  double width_m = 0.10;               // axial width
  double floor_below_axis_m = 0.1336;  // depth of the sump floor below the wheel axis
};

struct CylindricalSump {
  double radius_m = 0.125;        // housing shell radius
  double length_m = 0.10;         // axial length of the oil-filled segment
  double axis_offset_m = 0.0;     // housing axis below the wheel axis (0: coaxial)
};

// Construction option of a churning component: where h_e comes from.
struct ImmersionSpec {
  enum class Kind { GivenDepth, RectangularSump, CylindricalSump };
  Kind kind = Kind::GivenDepth;
  double depth_m = 0.020;          // h_e for GivenDepth
  double oil_volume_m3 = 1.2e-3;   // V_oil (erad2450.md: 1.2 l); also V_0 of the Changenet correlations
  double depth_floor_m = 1e-4;     // h_min of the smooth floor
  RectangularSump rectangular{};
  CylindricalSump cylindrical{};

  static ImmersionSpec given(double h_e_m, double V_oil_m3) {
    ImmersionSpec s;
    s.kind = Kind::GivenDepth;
    s.depth_m = h_e_m;
    s.oil_volume_m3 = V_oil_m3;
    return s;
  }
  static ImmersionSpec rectangular_sump(double V_oil_m3, const RectangularSump& g) {
    ImmersionSpec s;
    s.kind = Kind::RectangularSump;
    s.oil_volume_m3 = V_oil_m3;
    s.rectangular = g;
    return s;
  }
  static ImmersionSpec cylindrical_sump(double V_oil_m3, const CylindricalSump& g) {
    ImmersionSpec s;
    s.kind = Kind::CylindricalSump;
    s.oil_volume_m3 = V_oil_m3;
    s.cylindrical = g;
    return s;
  }
};

struct ImmersionParams {
  ImmersionSpec::Kind kind = ImmersionSpec::Kind::GivenDepth;
  ParamRef depth, oil_volume, depth_floor;  // depth only for GivenDepth
  ParamRef length, width, floor_below_axis;  // RectangularSump
  ParamRef radius, cyl_length, axis_offset;  // CylindricalSump
  ParamRef immersion_effect;                 // diagnosis effect churn_immersion: h_e (1 + beta)
};

// Declares the immersion parameters under "<prefix>." (call from the component's constructor).
ImmersionParams declare_immersion(Component& c, const std::string& prefix, const ImmersionSpec& s);

// Geometric immersion depth of a gear with tip radius R_t [m]; may be negative (gear above the oil).
template <class S>
S geometric_immersion_depth(const LocalView<S>& v, const ImmersionParams& p, const S& R_t) {
  switch (p.kind) {
    case ImmersionSpec::Kind::GivenDepth:
      return S(v(p.depth));
    case ImmersionSpec::Kind::RectangularSump: {
      const S z = v(p.oil_volume) / (v(p.length) * v(p.width));
      return z - (v(p.floor_below_axis) - R_t);
    }
    case ImmersionSpec::Kind::CylindricalSump: {
      const S z = sump::cylinder_fill_height(S(v(p.oil_volume)), S(v(p.radius)), S(v(p.cyl_length)));
      return z - (v(p.axis_offset) + v(p.radius) - R_t);
    }
  }
  return S(0.0);
}

// Immersion depth the correlations use: smooth floor at h_min.
template <class S>
S immersion_depth(const LocalView<S>& v, const ImmersionParams& p, const S& R_t) {
  const S h_min = v(p.depth_floor);
  return smath::softplus_floor(geometric_immersion_depth(v, p, R_t) * (1.0 + v(p.immersion_effect)), h_min, h_min);
}

}  // namespace edrive
