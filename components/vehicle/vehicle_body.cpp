#include "components/vehicle/vehicle_body.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

VehicleBody::VehicleBody(const ComponentContext& ctx, const VehicleBodySpec& spec)
    : Element(ctx), track_distance_(spec.track_distance) {
  // Defaults: erad2450.md, "Full vehicle".
  m_ = parameter("m", "kg", spec.m_kg, Range::positive(), "vehicle mass (erad2450.md: 2500 kg)");
  c_d_ = parameter("c_d", "1", spec.c_d, Range::non_negative(), "drag coefficient (erad2450.md: 0.35)");
  A_ = parameter("A", "m2", spec.A_m2, Range::non_negative(), "frontal area (erad2450.md: 2.65 m2)");
  rho_ = parameter("rho_air", "kg/m3", spec.rho_kg_m3, Range::non_negative(), "air density (erad2450.md: 1.18)");
  f_R0_ = parameter("f_R0", "1", spec.f_R0, Range::non_negative(), "rolling resistance, constant (erad2450.md: 0.007)");
  f_R1_ = parameter("f_R1", "1", spec.f_R1, Range::non_negative(),
                    "rolling resistance per (v / 100 km/h) (erad2450.md: 0.002)");
  f_R4_ = parameter("f_R4", "1", spec.f_R4, Range::non_negative(),
                    "rolling resistance per (v / 100 km/h)^4 (erad2450.md: 0)");
  g_ = parameter("g", "m/s2", spec.g_m_s2, Range::positive(), "gravitational acceleration");
  n_wheels_ = parameter("n_wheels", "1", spec.n_wheels, Range::at_least(1.0),
                        "wheels sharing the normal load equally (erad2450.md: 4)");
  v_eps_ = parameter("v_eps", "m/s", spec.v_eps_m_s, Range::positive(),
                     "standstill regularisation: resistances scale with tanh(v / v_eps)");
  road = translational_port("road", spec.v_start_m_s);
  slope = signal_input("slope", "%", 1.0);
  v_out = signal_output("v", "m/s", 10.0, spec.v_start_m_s);
  const double mg = spec.m_kg * spec.g_m_s2;
  F_roll = signal_output("F_roll", "N", std::max(1.0, 0.01 * mg));
  F_aero = signal_output("F_aero", "N", 100.0);
  F_slope = signal_output("F_slope", "N", std::max(1.0, 0.01 * mg));
  F_z = signal_output("F_z", "N", std::max(1.0, mg / spec.n_wheels), mg / spec.n_wheels);
  P_loss = signal_output("P_loss", "W", 1000.0);
  if (track_distance_) {
    x = variable("x", "m", VarKind::Differential, 100.0, 0.0);
    kinematics_ = equation("distance rate");
  }
}

std::string VehicleBody::type_name() const { return "VehicleBody"; }

std::optional<Component::KineticEnergyStorage> VehicleBody::kinetic_energy_storage() const {
  return KineticEnergyStorage{m_, road};
}

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(VehicleBody, [](edrive::System& s) -> edrive::Component& {
  edrive::VehicleBodySpec spec;
  spec.f_R4 = 0.001;  // exercise the (v/100)^4 term in the generic Jacobian test
  spec.v_start_m_s = 0.3;
  spec.track_distance = true;
  return s.add<edrive::VehicleBody>("body", spec);
})
