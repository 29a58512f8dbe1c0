// The gearbox with its thermal network on the test bench, driven by a bench run (issue 6): the input torque
// and the output speed follow the run's time series (optionally through a first-order lag that smooths measured
// inputs), the ambient follows the run's ambient column or a constant, and the losses heat the thermal network
// (models/thermal/gearbox_thermal_network.h). The temperatures change the viscosities and so the losses.
//
// The gearbox is either the physical one of the bench issue (every loss at the temperature of the part it
// heats) or any other builder with the same parts (the map-based gearbox, models/thermal/map_gearbox.h).
// Two energy meters (heat-flow sensor + integrator) record the heat the losses give off and the heat that
// leaves to the ambient, so the energy balance can be checked exactly.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lib/model.h"
#include "lib/result.h"
#include "models/gearbox/gearbox_builder.h"
#include "models/thermal/bench_run.h"
#include "models/thermal/gearbox_thermal_network.h"
#include "solver/sensitivity_result.h"
#include "solver/transient_solver.h"

namespace edrive::thermal {

struct ThermalBenchOptions {
  double input_lag_s = 0.0;   // > 0: first-order lag on both inputs (smooths measured torque and speed)
  double ambient_C = 15.0;    // used when the run has no ambient column
  std::optional<double> start_temp_C;  // default: the measured oil temperature (mean of the first 10 s), else the ambient at t0
  double output_interval_s = 0.0;      // 0: the run's own sample times
  // Forward sensitivities (IDAS) of the run with respect to these parameters (full names), e.g. the
  // heat-transfer coefficients nodes().alpha_params or an effect; empty: none.
  std::vector<std::string> sensitivity_params;
  bool sensitivity_error_control = true;  // off: faster, the sensitivities are then only as accurate as the states' steps
  bool energy_meters = true;  // the two integrators (off for steady-state solves: they have no steady state)
  // Algebraic unknowns out of the error test: a run may start with the bench at rest (torques grow from 0).
  TransientOptions solver = [] {
    TransientOptions o;
    o.suppress_algebraic_error_test = true;
    return o;
  }();
};

// Everything a run produces.
struct ThermalRunResult {
  std::vector<double> time_s;
  std::vector<std::pair<std::string, std::vector<double>>> temperatures_C;  // steel, oil, housing, ambient
  std::vector<std::string> loss_columns;            // one per loss source (e.g. loss_mesh_stage1_W)
  std::vector<std::string> loss_classes;            // its class per column (mesh, churning, bearings, seals, effects)
  std::vector<std::vector<double>> loss_W;          // [column][sample]
  std::vector<double> total_loss_W;                 // sum of the columns per sample
  std::map<std::string, double> class_energy_Wh;    // trapezoid of the class traces
  double loss_energy_J = 0.0;     // integral of the loss heat (integrator state, exact to the solver tolerance)
  double ambient_energy_J = 0.0;  // integral of the heat to the ambient
  double stored_energy_J = 0.0;   // change of the heat stored in the three capacities
  double oil_temp_max_C = 0.0, oil_temp_end_C = 0.0;
  // With a measured oil temperature: simulated minus measured at the run's samples.
  bool compared = false;
  double mean_dev_C = 0.0, std_dev_C = 0.0, max_abs_dev_C = 0.0;
  std::vector<double> oil_deviation_C;
  double wall_s = 0.0;
  SolverStats stats;
  Result raw;  // every unknown at the output times
  SensitivityResult sensitivities;  // when ThermalBenchOptions::sensitivity_params is set
  // d(oil temperature)/d(parameter) [K per parameter unit] at the output times, one row per sensitivity parameter.
  std::vector<std::vector<double>> oil_temp_sensitivity;
  const std::vector<double>& temperature(const std::string& node) const;
};

using GearboxFactory = std::function<gearbox::GearboxParts(System&)>;

class ThermalBench {
 public:
  // The physical gearbox of a data file with its "thermal" section.
  ThermalBench(const gearbox::GearboxSpec& spec, const BenchRun& run, const ThermalBenchOptions& options = {});
  // Any gearbox builder (e.g. the map-based one) with the data file's thermal network.
  ThermalBench(const gearbox::GearboxSpec& spec, const GearboxFactory& build, const BenchRun& run,
               const ThermalBenchOptions& options = {});

  ThermalRunResult simulate();
  // Changes a parameter (full name) for the next simulate(), e.g. a heat-transfer coefficient in a fit.
  void set_parameter(const std::string& name, double value) { model_.parameters().set(name, value); }
  double parameter(const std::string& name) const { return model_.parameters().value(name); }
  Model& model() { return model_; }
  // The warnings of every simulate() of this bench so far, each run's output times one occasion each.
  const WarningLog& warning_log() const { return warnings_; }
  const ThermalNodes& nodes() const { return nodes_; }
  const gearbox::GearboxParts& parts() const { return parts_; }
  const BenchRun& run() const { return run_; }
  // Heat stored in the capacities relative to the start, at a state [J] (each capacity's own law).
  double stored_heat_J(const double* y) const;
  // Start state: every temperature at the start temperature, the shafts at the run's first output speed.
  std::vector<double> initial_state() const;
  // The output times the run is recorded at.
  std::vector<double> output_times() const;
  // Start temperature of every node [K].
  double start_temperature_K() const { return T_start_K_; }

 private:
  Model model_;
  BenchRun run_;
  ThermalBenchOptions options_;
  gearbox::GearboxParts parts_;
  ThermalNodes nodes_;
  double T_start_K_ = 288.15;
  std::string loss_energy_unknown_, ambient_energy_unknown_;
  WarningLog warnings_;
};

}  // namespace edrive::thermal
