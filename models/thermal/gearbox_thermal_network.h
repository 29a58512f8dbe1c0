// The lumped thermal network of a gearbox (erad2450.md "Thermal model"): three thermal capacities (steel parts,
// oil fill, housing) and three convections, steel -> oil -> housing -> ambient air. The gearbox's loss heat
// ports are joined to the steel node (or the oil node, ThermalSpec::losses_into), so every loss is evaluated at
// the temperature of the part it heats.
//
// Parameter names a fit or a diagnosis addresses (prefix = the scope's name):
//   <scope>.steel_to_oil.alpha, <scope>.oil_to_housing.alpha, <scope>.housing_to_ambient.alpha   [W/(m2 K)]
//   <scope>.steel.C, <scope>.oil.C, <scope>.housing.C                                             [J/K]
#pragma once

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
  // Full names of the node temperatures, for traces and fits: {"steel", "<scope>.steel.port.T"}, ...
  std::vector<std::pair<std::string, std::string>> temperature_unknowns;
  std::vector<std::string> alpha_params;     // the three heat-transfer coefficients, in the path order
  std::vector<std::string> capacity_params;  // the three heat capacities, same order
  std::string ambient_heat_unknown;          // heat flow into the ambient [W] (name of the unknown)
};

// Builds the network into `scope` with every node starting at T_start_K. The oil's heat capacity is its mass
// at the fill temperature (mass is conserved as the oil expands) times c_p.
ThermalNodes build_thermal_network(System& scope, const gearbox::ThermalSpec& spec, const LubricantSpec& oil,
                                   double T_start_K);

// Total heat capacity of the network [J/K] (for time constants and checks).
double total_heat_capacity(const gearbox::ThermalSpec& spec, const LubricantSpec& oil);

}  // namespace edrive::thermal
