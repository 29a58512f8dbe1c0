#include "models/thermal/gearbox_thermal_network.h"

#include <fmt/format.h>

#include "components/thermal/convection.h"
#include "components/thermal/oil_volume.h"
#include "components/thermal/radiation.h"
#include "components/thermal/speed_dependent_convection.h"
#include "components/thermal/heat_flow_sensor.h"
#include "components/thermal/prescribed_temperature.h"
#include "components/thermal/thermal_capacity.h"
#include "lib/error.h"
#include "lib/units.h"

namespace edrive::thermal {

namespace {
// Oil mass from the fill volume at the fill temperature (physics.md 2.2 density law) [kg].
double oil_mass_kg(const gearbox::ThermalSpec& spec, const LubricantSpec& oil) {
  const double rho = oil.rho15_kg_m3 * (1.0 - oil.a_rho_per_K * (spec.oil_fill_temp_C - 15.0));
  return rho * spec.oil_volume_l * 1e-3;
}
}  // namespace

double total_heat_capacity(const gearbox::ThermalSpec& spec, const LubricantSpec& oil) {  // at the fill's c_p
  return spec.steel_mass_kg * spec.steel_cp_J_per_kgK + spec.housing_mass_kg * spec.housing_cp_J_per_kgK +
         oil_mass_kg(spec, oil) * spec.oil_cp_J_per_kgK;
}

ThermalNodes build_thermal_network(System& scope, const gearbox::ThermalSpec& spec, const LubricantSpec& oil,
                                   double T_start_K) {
  ThermalNodes n;
  auto& steel = scope.add<ThermalCapacity>("steel", spec.steel_mass_kg * spec.steel_cp_J_per_kgK, T_start_K);
  OilFill fill;
  fill.V_fill_m3 = spec.oil_volume_l * 1e-3;
  fill.T_fill_K = units::celsius_to_kelvin(spec.oil_fill_temp_C);
  fill.rho15_kg_per_m3 = oil.rho15_kg_m3;
  fill.a_rho_per_K = oil.a_rho_per_K;
  fill.c_p0_J_per_kgK = spec.oil_cp_J_per_kgK;
  auto& oil_fill = scope.add<OilVolume>("oil", T_start_K, fill);
  auto& housing = scope.add<ThermalCapacity>("housing", spec.housing_mass_kg * spec.housing_cp_J_per_kgK, T_start_K);
  auto& steel_oil = scope.add<SpeedDependentConvection>("steel_to_oil", spec.steel_to_oil_W_per_m2K, spec.steel_area_m2);
  auto& oil_housing = scope.add<Convection>("oil_to_housing", spec.oil_to_housing_W_per_m2K, spec.oil_area_m2);
  auto& housing_air = scope.add<Convection>("housing_to_ambient", spec.housing_to_ambient_W_per_m2K, spec.housing_area_m2);
  // Radiation of the housing: modelled when the data file gives an emissivity; otherwise present only as the
  // diagnosis effect (beta eps sigma A (T^4 - T_amb^4), eps = 0.9 of a painted housing; zero at beta = 0).
  const bool radiates = spec.housing_emissivity > 0.0;
  auto& radiation = scope.add<Radiation>("housing_radiation", radiates ? spec.housing_emissivity : 0.9, spec.housing_area_m2, radiates);
  auto& meter = scope.add<HeatFlowSensor>("heat_to_ambient");
  auto& ambient = scope.add<PrescribedTemperature>("ambient");
  scope.connect(steel.port, steel_oil.solid);
  scope.connect(steel_oil.fluid, oil_fill.port);
  scope.connect(oil_fill.port, oil_housing.solid);
  scope.connect(oil_housing.fluid, housing.port);
  scope.connect(housing.port, housing_air.solid);
  scope.connect(housing_air.fluid, meter.port_a);
  scope.connect(housing.port, radiation.port_a);
  scope.connect(radiation.port_b, meter.port_a);
  scope.connect(meter.port_b, ambient.port);
  n.steel = steel.port;
  n.oil = oil_fill.port;
  n.housing = housing.port;
  n.ambient = ambient.port;
  n.ambient_temperature = ambient.T_ref;
  n.splash_speed = steel_oil.w;
  n.loss_node = spec.losses_into == gearbox::LossHeatNode::Oil ? n.oil : n.steel;
  n.temperature_unknowns = {{"steel", steel.name() + ".port.T"}, {"oil", oil_fill.name() + ".port.T"},
                            {"housing", housing.name() + ".port.T"}};
  n.alpha_params = {steel_oil.name() + ".alpha0", oil_housing.name() + ".alpha", housing_air.name() + ".alpha"};
  n.capacity_params = {steel.name() + ".C", oil_fill.name() + ".V_fill", housing.name() + ".C"};
  const ThermalCapacity* steel_c = &steel;
  const OilVolume* oil_c = &oil_fill;
  const ThermalCapacity* housing_c = &housing;
  n.stored_heat_change = {[steel_c](double a, double b) { return steel_c->stored_heat_change(a, b); },
                          [oil_c](double a, double b) { return oil_c->stored_heat_change(a, b); },
                          [housing_c](double a, double b) { return housing_c->stored_heat_change(a, b); }};
  n.ambient_heat_unknown = meter.name() + ".Q_flow";
  return n;
}

}  // namespace edrive::thermal
