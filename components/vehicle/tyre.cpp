#include "components/vehicle/tyre.h"

#include <limits>

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Tyre::Tyre(const ComponentContext& ctx, const TyreSpec& spec) : Element(ctx), use_fz_input_(spec.normal_load_input) {
  r_ = parameter("r", "m", spec.r_m, Range::positive(), "rolling radius (erad2450.md: 0.336 m)");
  J_ = parameter("J", "kg.m2", spec.J_kg_m2, Range::non_negative(), "wheel rotational inertia (erad2450.md: 1.8 kg m2)");
  mu_ = parameter("mu", "1", spec.mu, Range::non_negative(), "peak friction coefficient (erad2450.md: 1)");
  B_ = parameter("B", "1", spec.B, Range::positive(), "magic formula stiffness factor (Simscape dry tarmac: 10)");
  // C in (0, 2) keeps sign(F_x) = sign(s), so the slip power is never negative.
  C_ = parameter("C", "1", spec.C, Range{0.0, 2.0, true, true}, "magic formula shape factor (Simscape dry tarmac: 1.9)");
  E_ = parameter("E", "1", spec.E, Range{-std::numeric_limits<double>::infinity(), 1.0, false, false},
                 "magic formula curvature factor (Simscape dry tarmac: 0.97)");
  v_min_ = parameter("v_min", "m/s", spec.v_min_m_s, Range::positive(), "low-speed floor of the slip denominator");
  F_z_ = parameter("F_z", "N", spec.F_z_N, Range::non_negative(),
                   "normal load if no F_z input (erad2450.md: 2500 kg g / 4 = 6131 N)");
  hub = rotary_port("hub", spec.w_start_rad_s);
  road = translational_port("road");
  if (use_fz_input_) F_z_in = signal_input("F_z", "N", 1000.0);
  F_x = signal_output("F_x", "N", 1000.0);
  slip = signal_output("slip", "1", 0.01);
  P_loss = signal_output("P_loss", "W", 100.0);
  heat_port = optional_heat_port("heat_port", 298.15);
}

std::string Tyre::type_name() const { return "Tyre"; }

std::optional<Component::KineticEnergyStorage> Tyre::kinetic_energy_storage() const { return KineticEnergyStorage{J_, hub}; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(Tyre, [](edrive::System& s) -> edrive::Component& {
  edrive::TyreSpec spec;
  spec.normal_load_input = true;
  spec.E = 0.3;
  return s.add<edrive::Tyre>("tyre", spec);
})
