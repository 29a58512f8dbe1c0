#include "components/vehicle/battery.h"

#include <fmt/format.h>

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Battery::Battery(const ComponentContext& ctx, const BatterySpec& spec) : Element(ctx) {
  U0_ = parameter("U0", "V", spec.U0_V, Range::positive(), "source voltage (erad2450.md: constant 340 V)");
  R_i_ = parameter("R_i", "Ohm", spec.R_i_ohm, Range::non_negative(), "internal resistance (erad2450.md: 0)");
  P_el = signal_input("P_el", "W", 1e4);
  I = signal_output("I", "A", 10.0);
  U = signal_output("U", "V", spec.U0_V, spec.U0_V);
  P_loss = signal_output("P_loss", "W", 10.0);
  E = signal_output("E", "J", 1e5, spec.E_start_J, VarKind::Differential);
}

std::string Battery::type_name() const { return "Battery"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(Battery, [](edrive::System& s) -> edrive::Component& {
  edrive::BatterySpec spec;
  spec.R_i_ohm = 0.1;
  return s.add<edrive::Battery>("battery", spec);
})
