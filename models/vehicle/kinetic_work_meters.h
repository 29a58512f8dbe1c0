// A KineticWorkMeter on every body that stores kinetic energy (Component::kinetic_energy_storage: inertias,
// wheels, tyres, the vehicle body), named "e_kinetic_<body>" (the body's name below the model, dots as '_').
// Whatever the body's type: a new kind of body that reports its storage is metered without an edit here.
#pragma once

#include <string>
#include <vector>

#include "lib/model.h"

namespace edrive::vehicle {

struct KineticMeter {
  int body_inertia = -1;   // the body's inertia or mass parameter (global index)
  int meter_inertia = -1;  // the meter's copy of it
  std::string work;        // the meter's state: work done on the body since the start [J]
};

// In component order (the order the stored kinetic energy is summed in).
std::vector<KineticMeter> add_kinetic_work_meters(Model& model);

// The meters' copies take the bodies' current inertias and masses (call before each run: after --set).
void copy_inertias_into_meters(ParameterSet& parameters, const std::vector<KineticMeter>& meters);

}  // namespace edrive::vehicle
