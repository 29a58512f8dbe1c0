#include "models/vehicle/wheels_and_brakes.h"

#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/tyre.h"
#include "models/vehicle/handle_names.h"

namespace edrive::vehicle {

namespace {

// Wheel k on the body's road port; its hub, contact force and (a tyre) slip power go into `out`.
void add_wheel(System& scope, const WheelsAndBrakesSpec& spec, int k, const std::string& name, WheelsAndBrakes& out) {
  const auto i = static_cast<std::size_t>(k);
  const double r_w = spec.wheel_radius_m;
  if (k >= 2 && spec.rear_tyre_slip) {
    TyreSpec ts;
    ts.r_m = r_w;
    ts.J_kg_m2 = spec.wheel_J_kg_m2;
    ts.w_start_rad_s = spec.body.v_start_m_s / r_w;
    auto& tyre = scope.add<Tyre>(name, ts);
    scope.connect(tyre.road, out.body->road);
    out.hub[i] = tyre.hub;
    out.slip_power.push_back(tyre.P_loss);
    out.contact_force[i] = unknown_name(tyre.F_x);
    out.contact_force_sign[i] = 1.0;
  } else {
    auto& wheel = scope.add<RigidWheel>(name, r_w, spec.wheel_J_kg_m2);
    scope.connect(wheel.road, out.body->road);
    out.hub[i] = wheel.hub;
    out.contact_force[i] = unknown_name(wheel, wheel.F);
  }
}

}  // namespace

WheelsAndBrakes add_wheels_and_brakes(System& scope, const WheelsAndBrakesSpec& spec, const SignalOutput& slope) {
  WheelsAndBrakes out;
  auto& body = scope.add<VehicleBody>("body", spec.body);
  scope.connect(slope, body.slope);
  out.body = &body;
  const char* corners[4] = {"fl", "fr", "rl", "rr"};
  for (int k = 0; k < 4; ++k) {
    const auto i = static_cast<std::size_t>(k);
    add_wheel(scope, spec, k, std::string("wheel_") + corners[k], out);
    WheelBrakeSpec bs;
    bs.w_d_rad_s = spec.brake_w_d_rad_s;
    auto& brake = scope.add<WheelBrake>(std::string("brake_") + corners[k], bs);
    scope.connect(brake.flange, out.hub[i]);
    out.brake[i] = &brake;
  }
  return out;
}

}  // namespace edrive::vehicle
