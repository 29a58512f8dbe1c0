// The lumped thermal network of a gearbox (erad2450.md "Thermal model"): three thermal capacities (steel parts,
// oil fill, housing) and three convections, steel -> oil -> housing -> ambient air. The gearbox's loss heat
// ports are joined to the steel node (or the oil node, ThermalSpec::losses_into), so every loss is evaluated at
// the temperature of the part it heats.
//
// The steel -> oil convection grows with the splash of the input shaft when the diagnosis effect h_speed is on
// (SpeedDependentConvection, nominal k_w = 0), so the network reads the input shaft speed `splash_speed`; the
// housing radiates to the ambient only through the effect "radiation" unless the data file gives an emissivity.
//
// Parameter names a fit or a diagnosis addresses (prefix = the scope's name):
//   <scope>.steel_to_oil.alpha0, <scope>.oil_to_housing.alpha, <scope>.housing_to_ambient.alpha   [W/(m2 K)]
//   <scope>.steel.C, <scope>.housing.C [J/K], <scope>.oil.V_fill [m3]   (heat capacities)
//   <scope>.steel_to_oil.effect.h_speed, <scope>.housing_radiation.effect.radiation,
//   <scope>.{steel,oil,housing}.effect.extra_mass                       (diagnosis effects, 0 = nominal)
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lib/model.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::thermal {

struct ThermalNodes {
  ThermalPort steel, oil, housing;  // the capacities' ports
  ThermalPort ambient;              // the ambient node (imposed temperature)
  ThermalPort loss_node;            // where the gearbox's losses go (steel or oil)
  SignalInput ambient_temperature;  // [K] signal the ambient follows
  SignalInput splash_speed;         // [rad/s] input shaft speed (connect a SpeedSensor)
  // Full names of the node temperatures, for traces and fits: {"steel", "<scope>.steel.port.T"}, ...
  std::vector<std::pair<std::string, std::string>> temperature_unknowns;
  std::vector<std::string> alpha_params;     // the three heat-transfer coefficients, in the path order
  std::vector<std::string> capacity_params;  // the three heat-capacity parameters, same order
  // Heat stored in the three capacities between two temperatures each [J], at the current parameter values:
  // stored_heat_change[k](T0, T1) for the node temperature_unknowns[k].
  std::vector<std::function<double(double, double)>> stored_heat_change;
  std::string ambient_heat_unknown;          // heat flow into the ambient [W] (name of the unknown)
};

// Builds the network into `scope` with every node starting at T_start_K. The oil's heat capacity is its mass
// at the fill temperature (mass is conserved as the oil expands) times c_p.
ThermalNodes build_thermal_network(System& scope, const gearbox::ThermalSpec& spec, const LubricantSpec& oil,
                                   double T_start_K);

// Total heat capacity of the network [J/K] (for time constants and checks).
double total_heat_capacity(const gearbox::ThermalSpec& spec, const LubricantSpec& oil);

}  // namespace edrive::thermal
