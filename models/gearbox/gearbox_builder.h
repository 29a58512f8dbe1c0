// Turns a GearboxSpec (a gearbox data file) into a subsystem of library components, one step per kind of part:
// one inertia per shaft (rigid couplings join shafts), a GearPair per stage, a BearingSchaeffler per bearing,
// ShaftStatics per supported shaft feeding the bearings' load ports (fixed loads for the others), a SealIsoTr14179
// per seal, the churning of the dipping gear, the diagnosis effect sites, and every heat port joined to one oil
// heat node. A new gearbox is a new data file, not new C++.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lib/model.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::gearbox {

// One entry of the loss breakdown: the class column name and the heat port whose flow is that loss.
struct LossSource {
  std::string column;     // e.g. "loss_mesh_stage1_W", "loss_bearing_B12_W"
  std::string loss_class; // "mesh", "churning", "bearings", "seals"
  ThermalPort heat_port;
};

// Handles into the built gearbox.
struct GearboxParts {
  RotaryPort input;   // input shaft flange
  RotaryPort output;  // output shaft flange
  ThermalPort oil;    // the common heat node every loss goes to
  std::vector<LossSource> losses;
  // Temperature probes of the housing (the bearings' housing ports; no heat flows through them). The bench joins
  // them to the oil node (isothermal), a thermal model to its housing node; left unconnected each sits at 40 degC.
  std::vector<ThermalPort> housing_probes;
  double ratio = 1.0;  // input speed / output speed
  // Full parameter names of the calibration factors per loss class ("mesh" -> {...}).
  std::map<std::string, std::vector<std::string>> class_factor_params;
};

struct BuildOptions {
  double shaft_inertia_floor_kg_m2 = 1e-4;  // a shaft without gears still carries a small inertia
  double steel_density_kg_m3 = 7850.0;      // gears as solid discs at the pitch radius for their inertia
};

// Builds the gearbox into `scope` (e.g. a subsystem "gearbox" of a bench model).
GearboxParts build_gearbox(System& scope, const GearboxSpec& spec, const BuildOptions& options = {});

}  // namespace edrive::gearbox
