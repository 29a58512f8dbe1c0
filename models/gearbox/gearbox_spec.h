// The data of a gearbox, as read from a gearbox data file (docs/gearbox-template.md): shafts, gears, stages,
// bearings, seals, lubricants, the dipping gear, and the record of assumed values. Every word of the data file's
// vocabulary is held as its enum (gearbox_vocabulary.h). A new gearbox is a new data file; build_gearbox turns the
// spec into a model of library components.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/lubricant/lubricant.h"
#include "models/gearbox/gearbox_vocabulary.h"

namespace edrive::gearbox {

struct ShaftSpec {
  std::string id;
  std::string comment;
};

// Rigid coupling of two shafts (spline, locked differential): same speed.
struct CouplingSpec {
  std::string a, b;
  std::string comment;
};

struct GearSpec {
  std::string id, shaft;
  int z = 0;
  double m_n_mm = 0, alpha_n_deg = 20, beta_deg = 0;
  gear::GearHand hand = gear::GearHand::Right;
  double b_mm = 0, d_a_mm = 0, d_f_mm = 0;
  double x_mm = 0;               // axial position on the shaft (same axis as the bearings)
  std::string comment;
};

struct StageSpec {
  std::string id, pinion, wheel;
  double centre_distance_mm = 0;
  MeshLossMethod method = MeshLossMethod::Niemann;
  gear::GearLossFactorForm hv_form = gear::GearLossFactorForm::RigidSharing;
  double R_a_um = 0.5, X_L = 1.0, K_A = 1.0;
  // Direction from the pinion's axis to the wheel's axis in the housing's transverse plane [deg] (for statics).
  double direction_deg = 0;
  std::string comment;
};

struct BearingSpec {
  std::string id, shaft;
  BearingType type = BearingType::DeepGrooveBall;  // required in the data file
  double d_mm = 0, D_mm = 0, B_mm = 0, C0_kN = 0, C_kN = 0;
  std::string lubricant;
  double f0 = 0, f1 = 0, Y = 0;
  std::optional<double> x_mm;        // axial position (needed on shafts with gears)
  double radial_load_N = 0, axial_load_N = 0;  // fixed loads on shafts without gears
  std::string comment;
};

struct SealSpec {
  std::string id, shaft;
  double d_mm = 0;
  bool contactless = false;
  double c_W_per_mm2_rpm = 7.69e-6;
  std::string comment;
};

struct ShaftSupportSpec {
  std::string shaft;
  std::string bearing_a, bearing_b;
  AxialSupport axial = AxialSupport::LocatingA;  // A, B: bearing_a, bearing_b
  std::string comment;
};

struct ChurningSpec {
  std::string gear;
  ChurningLaw method = ChurningLaw::Changenet;
  ImmersionModel immersion = ImmersionModel::Given;
  double depth_mm = 0;               // given
  double oil_volume_l = 1.2;
  double sump_length_mm = 0, sump_width_mm = 0, sump_floor_below_axis_mm = 0;  // rectangular_sump
  // ISO/TR 14179-2 housing data.
  double housing_side_area_m2 = 0.06, housing_circumference_m = 1.0;
  std::string comment;
};

// The lumped thermal model of the gearbox (erad2450.md "Thermal model"): losses heat the steel parts; steel ->
// oil, oil -> housing, housing -> ambient air by convection (conduction steel -> housing neglected).
struct ThermalSpec {
  double steel_mass_kg = 20.0, steel_cp_J_per_kgK = 460.0;
  double steel_area_m2 = 0.75, steel_to_oil_W_per_m2K = 320.0;
  double housing_mass_kg = 11.0, housing_cp_J_per_kgK = 896.0;
  double housing_area_m2 = 0.6, housing_to_ambient_W_per_m2K = 30.0;
  double oil_volume_l = 1.2, oil_fill_temp_C = 15.0, oil_cp_J_per_kgK = 1991.0;
  double oil_area_m2 = 0.6, oil_to_housing_W_per_m2K = 300.0;
  double housing_emissivity = 0.0;  // 0: no radiation modelled (the reference model has none)
  LossHeatNode losses_into = LossHeatNode::Steel;  // the node every loss heat port is joined to
  std::string comment;
};

// The envelope the gearbox is rated for (docs/gearbox-template.md "Rating"). Measured rows outside it are refused
// by the commands that read measured maps unless the user passes --allow-outside-rating. Each limit is optional;
// torque and speed limits may be given at the input (e-machine) or at the output flange.
struct RatingSpec {
  std::optional<double> max_input_torque_Nm, max_output_torque_Nm;
  std::optional<double> max_input_speed_rpm, max_output_speed_rpm;
  std::optional<std::pair<double, double>> oil_temp_C;  // [low, high]
  std::string comment;
};

struct Assumption {
  std::string field;
  std::string comment;
};

struct GearboxSpec {
  std::string source;  // file it was read from
  std::string name;
  std::string description;
  std::map<std::string, LubricantSpec> lubricants;
  std::vector<ShaftSpec> shafts;
  std::vector<CouplingSpec> couplings;
  std::vector<GearSpec> gears;
  std::vector<StageSpec> stages;
  std::vector<BearingSpec> bearings;
  std::vector<SealSpec> seals;
  std::vector<ShaftSupportSpec> supports;
  std::optional<ChurningSpec> churning;
  std::string input_shaft, output_shaft;
  std::string oil;  // lubricant id of the gearbox oil (gears, churning)
  std::vector<Assumption> assumptions;
  std::optional<ThermalSpec> thermal;     // the lumped thermal network, if the data file has one
  std::optional<RatingSpec> rating;       // the rated envelope, if the data file has one
  std::map<std::string, double> effects;  // diagnosis effects switched on (id -> beta), applied by the builder

  const GearSpec& gear(const std::string& id) const;
  double overall_ratio() const;  // input speed / output speed
};

// Reads and validates a gearbox data file; throws InputError naming file, JSON path and problem.
GearboxSpec read_gearbox_spec(const std::string& path);

}  // namespace edrive::gearbox
