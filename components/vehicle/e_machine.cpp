#include "components/vehicle/e_machine.h"

#include <numbers>

#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

EMachine::EMachine(const ComponentContext& ctx, const EMachineSpec& spec) : Element(ctx) {
  T_max_ = parameter("T_max", "N.m", spec.T_max_N_m, Range::positive(), "max motoring torque (erad2450.md: 626 N m)");
  P_max_ = parameter("P_max", "W", spec.P_max_W, Range::positive(), "max motoring power (erad2450.md: 245 kW)");
  T_max_gen_ = parameter("T_max_gen", "N.m", spec.T_max_gen_N_m, Range::positive(), "max generating torque (626 N m)");
  P_max_gen_ = parameter("P_max_gen", "W", spec.P_max_gen_W, Range::positive(), "max generating power (245 kW)");
  w_max_ = parameter("w_max", "rad/s", spec.n_max_rpm * std::numbers::pi / 30.0, Range::positive(),
                     "speed limit (erad2450.md: 16 500 rpm = 1727.88 rad/s)");
  fade_ = parameter("fade_fraction", "1", spec.fade_fraction, Range{0.0, 1.0, true, false},
                    "torque fades to 0 over the last fade_fraction * w_max below w_max");
  T_lag_ = parameter("T_lag", "s", spec.T_lag_s, Range::positive(), "torque lag time constant");
  flange = rotary_port("flange");
  tau_ref = signal_input("tau_ref", "N.m", 100.0);
  tau = signal_output("tau", "N.m", 100.0, spec.tau_start_N_m);
  P_el = signal_output("P_el", "W", 1e4);
  P_loss = signal_output("P_loss", "W", 1e3);
  heat_port = optional_heat_port("heat_port", 298.15);
  tau_lag = variable("tau_lag", "N.m", VarKind::Differential, 100.0, spec.tau_start_N_m);
  lag_ = equation("torque lag");
  if (!spec.eta_values.empty()) {
    for (double e : spec.eta_values)
      if (!(e > 0.0 && e <= 1.0))
        throw ModelError(fmt::format("component '{}': efficiency map values must be in (0, 1] (got {})", name(), e));
    eta_.emplace(name() + ".eta", std::array<std::vector<double>, 2>{spec.eta_w_rad_s, spec.eta_tau_N_m},
                 spec.eta_values, Interpolation::Linear, Extrapolation::Hold);
  }
}

std::string EMachine::type_name() const { return "EMachine"; }

}  // namespace edrive

namespace {
// Representative instance with an efficiency map (illustrative values, not erad2450.md data).
edrive::Component& make_registered_e_machine(edrive::System& s) {
  edrive::EMachineSpec spec;
  spec.eta_w_rad_s = {0.0, 0.5, 3.0, 2000.0};
  spec.eta_tau_N_m = {0.0, 10.0, 300.0, 700.0};
  spec.eta_values = {0.80, 0.85, 0.88, 0.86,  //
                     0.82, 0.90, 0.93, 0.90,  //
                     0.84, 0.92, 0.96, 0.93,  //
                     0.85, 0.93, 0.95, 0.91};
  return s.add<edrive::EMachine>("machine", spec);
}
}  // namespace

EDRIVE_REGISTER_COMPONENT(EMachine, make_registered_e_machine)
