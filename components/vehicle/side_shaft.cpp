#include "components/vehicle/side_shaft.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

SideShaft::SideShaft(const ComponentContext& ctx, const SideShaftSpec& spec) : Element(ctx) {
  // The stiffness parameter is stored in SI (N m/rad); the spec takes the data's N m/deg.
  c_ = parameter("c", "N.m/rad", spec.c_N_m_per_deg / kRadPerDeg, Range::non_negative(),
                 "torsional stiffness (erad2450.md: 200 N m/deg = 11459.156 N m/rad)");
  d_ = parameter("d", "N.m.s/rad", spec.d_N_m_s_per_rad, Range::non_negative(),
                 "torsional damping (erad2450.md: 0.03 N m/(rad/s))");
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  heat_port = optional_heat_port("heat_port", 298.15);
  tau = signal_output("tau", "N.m", 100.0);
  P_loss = signal_output("P_loss", "W", 1.0);
  phi = variable("phi", "rad", VarKind::Differential, 1e-2, spec.phi_start_rad);
  kinematics_ = equation("twist rate");
}

std::string SideShaft::type_name() const { return "SideShaft"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(SideShaft, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::SideShaft>("side_shaft");
})
