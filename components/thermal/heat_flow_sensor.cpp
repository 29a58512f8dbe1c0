#include "components/thermal/heat_flow_sensor.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

HeatFlowSensor::HeatFlowSensor(const ComponentContext& ctx) : Element(ctx) {
  port_a = thermal_port("port_a");
  port_b = thermal_port("port_b");
  Q_flow = signal_output("Q_flow", "W", 100.0);
}

std::string HeatFlowSensor::type_name() const { return "HeatFlowSensor"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(HeatFlowSensor, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::HeatFlowSensor>("heat_sensor");
})
