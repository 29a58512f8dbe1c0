// The vehicle's gearbox with its thermal network (docs/vehicle.md "The model"):
//   gearbox (physical or map-based) in subsystem "gearbox" -> HeatFlowSensor "gearbox_loss_heat" (the loss meter's
//   signal) -> lumped network in subsystem "thermal" (steel -> oil -> housing -> ambient), the ambient at the
//   Constant "ambient"; every node starts at T_start.
// The components keep the names the results use (vehicle.gearbox.*, vehicle.thermal.*, vehicle.ambient, ...).
#pragma once

#include "components/thermal/heat_flow_sensor.h"
#include "lib/grid_table.h"
#include "lib/model.h"
#include "models/gearbox/gearbox_builder.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/gearbox_thermal_network.h"
#include "models/thermal/gearbox_variant.h"

namespace edrive::vehicle {

struct VehicleGearbox {
  gearbox::GearboxParts parts;
  thermal::ThermalNodes nodes;
  const HeatFlowSensor* loss_heat = nullptr;  // Q_flow: the gearbox's loss heat into the network
};

// `spec` has a thermal section, `oil` is its lubricant; `loss_table`: the map for GearboxVariant::Map (ignored for
// the physical gearbox).
VehicleGearbox add_vehicle_gearbox(System& scope, const gearbox::GearboxSpec& spec, const LubricantSpec& oil,
                                   thermal::GearboxVariant variant, const Table3D* loss_table, double T_start_K,
                                   double T_ambient_K);

}  // namespace edrive::vehicle
