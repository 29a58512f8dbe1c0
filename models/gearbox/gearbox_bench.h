// The gearbox on its test bench (erad2450.md "Test bench"): the input torque is imposed on the input shaft,
// the output speed on the output shaft, the oil temperature on the oil heat node (the heat flows into it are
// the losses). A map point asks for an output torque: an inverse set-point finds the input torque that gives it,
// inside the same steady-state solve. Motor mode: power flows input -> output; generator (coast) mode: the
// bench drives the output and the input absorbs (negative torques), so the driving and driven gears swap.
//   loss = P_in - P_out = T_in w_in - T_out w_out   (both modes; equal to the sum of the heat flows)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/model.h"
#include "models/analysis/operating_point.h"
#include "models/gearbox/gearbox_builder.h"
#include "solver/steady_state_solver.h"

namespace edrive::gearbox {

class GearboxBench {
 public:
  // Builds the bench around a gearbox from its data file spec.
  explicit GearboxBench(const GearboxSpec& spec);
  // Builds the bench around a gearbox built by `build` (e.g. a C++ model file) into the subsystem it is given.
  GearboxBench(const std::string& name, const std::function<GearboxParts(System&)>& build);

  // Steady state at one operating point, warm-started from the previous solution.
  analysis::MapPoint solve(const analysis::OperatingPoint& op);
  // The whole list in order (each warm-started from the previous point).
  std::vector<analysis::MapPoint> solve_all(const std::vector<analysis::OperatingPoint>& ops);

  Model& model() { return model_; }
  // The warnings at the operating points solved so far (the steady-state solver's workspace: one occasion each).
  WarningLog& warning_log() { return solver_->warning_log(); }
  const GearboxParts& parts() const { return parts_; }
  double ratio() const { return parts_.ratio; }
  const std::vector<double>& last_state() const { return y_; }
  // Forgets the warm start: the next solve starts from the model's start values.
  void reset_state() { y_ = model_.start_values(); }
  // Sum of the heat flows into the oil node at the last solution [W] (the power-balance check).
  double last_heat_to_oil_W() const { return last_heat_W_; }
  // Sets the calibration factor of a loss class ("mesh", "churning", "bearings", "seals") on every component.
  void set_class_factor(const std::string& loss_class, double factor);
  std::vector<std::string> loss_classes() const;
  std::vector<std::string> breakdown_columns() const;
  // Names of the parameters the bench's set-points live in.
  int torque_setpoint_param() const { return p_torque_; }
  int speed_param() const { return p_speed_; }
  int oil_temperature_param() const { return p_temp_; }
  // Input power minus output power at a state [W].
  double loss_at(const std::vector<double>& y) const;

 private:
  void finish();
  Model model_;
  GearboxParts parts_;
  std::unique_ptr<SteadyStateSolver> solver_;
  std::vector<double> y_;
  int p_torque_ = -1, p_speed_ = -1, p_temp_ = -1;
  RotaryPort input_, output_;
  int i_tin_ = -1, i_tout_ = -1;  // unknown indices of the input torque command and the output torque
  double last_heat_W_ = 0.0;
  ThermalPort oil_port_;
  VarRef oil_q_;
  detail::PortHandle oil_fixed_;
};

}  // namespace edrive::gearbox
