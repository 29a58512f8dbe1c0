// The eRAD2450 SUV on a driving cycle (issue 7 item 2): the full vehicle around the reference gearbox.
//
//   cycle v_ref, a_ref (central difference), slope -> Driver -> VehicleControlUnit (series regeneration)
//   EMachine -> rotor Inertia (0.072 kg m2) -> gearbox (physical, or map-based; both with the thermal network)
//   -> output TorqueSensor -> OpenDifferential -> SideShaft (x2) -> PowerSensor -> Tyre rear (x2) -> body
//   front RigidWheel (x2): braked only; a WheelBrake on every hub; Battery fed with EMachine.P_el
//   thermal network (steel, oil, housing, ambient 25 degC), started at 25 degC; splash speed = gearbox input speed.
// Assembled from its parts (models/vehicle/): the gearbox with its thermal network, the cycle signals, the wheels
// and brakes, the drive line, the driver and VCU, the battery, the balance meters. They add their components to
// the model's own scope, not to subsystems, so the names stay "vehicle.<component>" (vehicle.side_shaft_l.phi).
//
// Every term of the energy balance is an integrator state (models/vehicle/energy_meters.h), so the balance
//   battery = battery loss + machine loss + gearbox loss heat + side-shaft damping + brakes + rolling/aero
//             + slope work + change of kinetic energy + change of side-shaft spring energy
// closes to the solver tolerance. Data: erad2450.md "Full vehicle" (docs/components/vehicle.md).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/vehicle/battery.h"
#include "components/vehicle/vehicle_body.h"
#include "lib/grid_table.h"
#include "lib/model.h"
#include "lib/result.h"
#include "models/gearbox/gearbox_builder.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/thermal/gearbox_thermal_network.h"
#include "models/thermal/gearbox_variant.h"
#include "models/vehicle/balance_meters.h"
#include "models/vehicle/cycle_signals.h"
#include "models/vehicle/drive_cycle.h"
#include "models/vehicle/driveline.h"
#include "models/vehicle/driver_and_vcu.h"
#include "models/vehicle/dwell_classification.h"
#include "models/vehicle/stored_energy.h"
#include "models/vehicle/vehicle_gearbox.h"
#include "models/vehicle/wheels_and_brakes.h"
#include "solver/transient_solver.h"

namespace edrive::erad2450 {

using thermal::GearboxVariant;

struct VehicleOptions {
  // Physical: every loss at its part's temperature; Map: the 3-D loss table.
  GearboxVariant gearbox = GearboxVariant::Physical;
  std::optional<Table3D> loss_table;  // for Map: the table (default: generated from the gearbox, ~0.35 s)
  double ambient_C = 25.0;            // issue 7: start and ambient temperature 25 degC
  double start_temp_C = 25.0;
  double output_interval_s = 0.5;     // output grid (post-processing and traces); the solver steps freely
  // Coast-down: the driver is replaced by accelerate = brake = 0 (machine off, no friction brake).
  bool machine_off = false;
  std::optional<double> v_start_kmh;  // start speed (default: the cycle's first target speed)
  std::optional<double> stop_s;       // end of the run (default: the cycle's end)
  double wheel_radius_m = 0.336;      // erad2450.md
  double wheel_J_kg_m2 = 1.8;         // erad2450.md, each wheel
  double rotor_J_kg_m2 = 0.072;       // erad2450.md
  VehicleBodySpec body{};             // erad2450.md defaults
  // Rear wheels with longitudinal slip (Tyre, Pacejka) instead of rolling without slip (RigidWheel). Default on:
  // with rigid wheels the drive line's torsional mode (rotor + gearbox against the car through the side shafts,
  // ~10 Hz) has only the side shafts' 0.03 N m s/rad as damping (zeta ~ 1e-4), rings on every torque change and
  // costs IDAS ~10x the steps; the tyre slip is the physical damper. The slip power is a term of the balance.
  bool rear_tyre_slip = true;
  // WheelBrake damping fade speed w_d [rad/s] (the component default 0.1, an assumption).
  double brake_w_d_rad_s = 0.1;
  // Driver's accelerate-cut width b_cut [1] (component default 1e-4 = erad2450.md: "the accelerate command is cut
  // when braking exceeds 1e-4"). 0.01 here (accelerate fades out over the first 1 % of brake, 245 N): with 1e-4
  // the fade takes ~50 us at a brake onset; the runs complete (since session 4) but take 27 % more steps, see
  // docs/vehicle.md. The data value stays available (b_cut = 1e-4 here or --set).
  double driver_b_cut = 0.01;
  // Driver's command lag T_f [s] (the component default 0.05 s, an assumption).
  double driver_T_f_s = 0.05;
  // Parameter values set after assembly (full names, e.g. "vehicle.side_shaft_l.d"), for studies and checks.
  std::map<std::string, double> parameters;
  TransientOptions solver = default_solver_options();
  // Absolute tolerances per unknown the cycle runs use unless `solver` sets them
  // (Erad2450Vehicle::default_absolute_tolerances(), models/erad2450/vehicle_solver_settings.cpp for why).
  // false: none of them; every unknown then uses solver.atol x nominal (or solver.absolute_tolerances), e.g. for
  // a tolerance study (`edrive cycle --atol`).
  bool apply_default_absolute_tolerances = true;
  // Absolute tolerances per unit [in that unit] for the unknowns neither `solver` nor the list above names
  // (TransientOptions::unit_absolute_tolerances; a unit `solver` already sets keeps its value).
  static std::map<std::string, double> default_unit_tolerances();
  static TransientOptions default_solver_options();
};

// The exactly metered energy terms of a run [J] (integrator states; changes from the start state).
struct EnergyTerms {
  double battery_J = 0;          // energy drawn from the cells (net; < 0 if charged on balance)
  double battery_discharge_J = 0, battery_regen_J = 0;  // electrical energy out of / back into the battery
  double battery_loss_J = 0;     // internal resistance (0 with R_i = 0)
  double machine_loss_J = 0;     // e-machine (0 with efficiency 1)
  double gearbox_loss_J = 0;     // heat the gearbox losses give off (heat-flow meter into the thermal network)
  double side_shaft_damping_J = 0;
  double brake_front_J = 0, brake_rear_J = 0;  // friction brakes
  double road_loss_J = 0;        // rolling + aerodynamic resistance work
  double tyre_slip_J = 0;        // slip power of the rear tyres (0 with rigid wheels)
  double slope_J = 0;            // work against the slope force (potential energy)
  double kinetic_change_J = 0;   // body, wheels, rotor, gearbox shafts: the integrated work done on them (meters)
  // The same change from the states, sum J (w1^2 - w0^2) / 2, and its difference from the metered work relative to
  // the battery discharge: the integration error of the quadratic invariant (see models/vehicle/energy_meters.h).
  double kinetic_change_states_J = 0;
  double kinetic_integration_error = 0;
  double spring_change_J = 0;    // side-shaft twist
  double wheel_drive_J = 0;      // positive work delivered at the rear hubs (side shafts -> wheels)
  double wheel_brake_J = 0;      // work the wheels return into the drive line (regeneration + drag)
  double residual_J = 0;         // battery - sum of the terms
  double relative_error = 0;     // |residual| / battery discharge
  double sum_of_terms_J() const;
};

struct CycleResult {
  std::string cycle;
  GearboxVariant gearbox = GearboxVariant::Physical;
  double duration_s = 0.0;
  std::vector<double> time_s;
  // Time series at the output samples (name -> values), written to the traces CSV in this order.
  std::vector<std::pair<std::string, std::vector<double>>> series;
  const std::vector<double>& trace(const std::string& name) const;

  double distance_km = 0.0;           // integrator of the body speed
  double cycle_distance_km = 0.0;     // the trace's own distance (trapezoid)
  double speed_max_error_kmh = 0.0, speed_rms_error_kmh = 0.0;  // v_ref - v at the output samples
  double mean_abs_output_torque_Nm = 0.0, mean_output_speed_rpm = 0.0;  // time means over the whole run
  double oil_temp_min_C = 0.0, oil_temp_max_C = 0.0, oil_temp_end_C = 0.0;
  EnergyTerms energy;
  std::vector<std::string> loss_columns, loss_classes;  // per loss source (column, class)
  std::map<std::string, double> source_energy_Wh;       // per loss column (trapezoid of the traces)
  std::map<std::string, double> class_energy_Wh;        // per class: mesh, churning, bearings, seals (or map)
  std::map<std::string, double> class_share;            // class energy / total of the classes
  double loss_energy_Wh = 0.0;                           // exact (the heat meter)
  vehicle::DwellClassification dwell;
  double wall_s = 0.0;
  int unknowns = 0;
  SolverStats stats;
  Result raw;  // every unknown at the output times
};

// The map-based gearbox's table for this gearbox (generated on the bench over the default grid).
Table3D generate_vehicle_loss_table(const gearbox::GearboxSpec& spec);

class Erad2450Vehicle {
 public:
  Erad2450Vehicle(const gearbox::GearboxSpec& spec, const vehicle::DriveCycle& cycle, const VehicleOptions& options = {});

  // Solver options (vehicle_solver_settings.cpp), the run, then the post-processing of the traces, losses,
  // figures and the energy balance.
  CycleResult simulate();

  Model& model() { return model_; }
  const Model& model() const { return model_; }
  const gearbox::GearboxParts& gearbox() const { return gearbox_.parts; }
  const thermal::ThermalNodes& thermal_nodes() const { return gearbox_.nodes; }
  const vehicle::DriveCycle& cycle() const { return cycle_; }
  const VehicleOptions& options() const { return options_; }
  double ratio() const { return gearbox_.parts.ratio; }
  // Start state: temperatures at the start temperature, every speed consistent with v_start.
  std::vector<double> initial_state() const;
  std::vector<double> output_times() const;
  // Kinetic energy of every inertia (body, wheels, rotor, gearbox shafts) and the side shafts' spring energy at a state.
  double kinetic_energy_J(const double* y) const { return stored_.kinetic_J(y); }
  double spring_energy_J(const double* y) const { return stored_.spring_J(y); }
  // The energy terms from the start to output sample s of a run.
  EnergyTerms energy_terms(const Result& r, std::size_t s) const;
  // Effective mass 2 E_kin / v^2 of the rolling vehicle (all inertias referred to the body) [kg].
  double effective_mass_kg() const;
  // Absolute tolerances by unknown (full names, from the components built), see vehicle_solver_settings.cpp.
  std::map<std::string, double> default_absolute_tolerances() const;
  // options().solver with the default tolerances and the step cap applied.
  TransientOptions solver_options() const;

  // Names of the unknowns the post-processing reads (full names).
  struct Names {
    std::string v, v_ref, a_ref, slope, out_torque, machine_tau, machine_P_el, T_regen, T_demand, accelerate, brake;
    std::string F_roll, F_aero, F_slope, hub_power_l, hub_power_r, wheel_F[4];
    double wheel_F_sign[4] = {-1, -1, -1, -1};  // propulsive force on the body = sign * wheel_F
    std::string heat_to_ambient;
    vehicle::BalanceMeters meters;            // the energy meters' states
    std::string machine_speed, output_speed;  // "<port>.w" across names
  };
  const Names& names() const { return names_; }

 private:
  void validate_inputs() const;
  void build();
  void collect_names(const vehicle::CycleSignals& signals, const vehicle::DriverAndVcu& controls);
  // Every speed of the drive line and the wheels at the body speed v [m/s] (into y, by the ports' factors).
  void set_rolling_speeds(std::vector<double>& y, double v) const;
  Result run();
  // Post-processing steps, each adding its part to `out` (vehicle_cycle_result.cpp).
  void add_signal_traces(CycleResult& out) const;
  void add_temperature_and_loss_traces(CycleResult& out) const;
  void add_tracking_and_means(CycleResult& out) const;
  void add_energy_balance(CycleResult& out) const;

  Model model_;
  gearbox::GearboxSpec spec_;
  vehicle::DriveCycle cycle_;
  VehicleOptions options_;
  vehicle::VehicleGearbox gearbox_;
  vehicle::WheelsAndBrakes wheels_;
  vehicle::Driveline driveline_;
  const Driver* driver_ = nullptr;  // nullptr with machine_off
  vehicle::StoredEnergy stored_;
  Names names_;
  mutable std::map<std::string, int> meter_columns_;  // meter name -> result column (-1: meter absent), filled on first use
  double T_start_K_ = 298.15;
  double v_start_m_s_ = 0.0;
};

}  // namespace edrive::erad2450
