// Ideal heat-flow sensor (Modelica HeatTransfer.Sensors.HeatFlowSensor): port_a and port_b are at one
// temperature, T_a - T_b = 0, and the heat flow Q_flow [W] from a to b is available as a signal. Used to
// meter the heat a network exchanges (e.g. with the ambient) for energy balances.
#pragma once

#include "lib/component.h"

namespace edrive {

class HeatFlowSensor final : public Element<HeatFlowSensor> {
 public:
  explicit HeatFlowSensor(const ComponentContext& ctx);
  std::string type_name() const override;

  ThermalPort port_a, port_b;
  SignalOutput Q_flow;  // [W], positive from a to b

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r.flow(port_a) += v(Q_flow);
    r.flow(port_b) -= v(Q_flow);
    r[Q_flow] = v(port_a) - v(port_b);  // the output's row holds the equal-temperature constraint
  }
};

}  // namespace edrive
