#include "models/vehicle/vehicle_gearbox.h"

#include "components/signal/constant.h"
#include "lib/error.h"
#include "models/thermal/loss_table.h"

namespace edrive::vehicle {

VehicleGearbox add_vehicle_gearbox(System& scope, const gearbox::GearboxSpec& spec, const LubricantSpec& oil,
                                   thermal::GearboxVariant variant, const Table3D* loss_table, double T_start_K,
                                   double T_ambient_K) {
  VehicleGearbox out;
  auto& gb = scope.add_subsystem("gearbox");
  if (variant == thermal::GearboxVariant::Physical)
    out.parts = gearbox::build_gearbox(gb, spec);
  else
    out.parts = thermal::build_map_gearbox(gb, spec.overall_ratio(), *loss_table);
  if (!out.parts.oil.valid()) throw ModelError("vehicle: the gearbox has no loss component with a heat port");
  auto& th = scope.add_subsystem("thermal");
  out.nodes = thermal::build_thermal_network(th, *spec.thermal, oil, T_start_K);
  auto& ambient = scope.add<Constant>("ambient", T_ambient_K, "K");
  scope.connect(ambient.y, out.nodes.ambient_temperature);
  auto& loss_heat = scope.add<HeatFlowSensor>("gearbox_loss_heat");
  scope.connect(out.parts.oil, loss_heat.port_a);
  scope.connect(loss_heat.port_b, out.nodes.loss_node);
  out.loss_heat = &loss_heat;
  return out;
}

}  // namespace edrive::vehicle
