// Steady state: solves F(t, y, y' = 0) = 0 directly by damped Newton with the KLU-factorised exact
// Jacobian dF/dy, warm-started from a guess (a neighbouring operating point). If Newton fails, a transient
// run from the guess brings the state close to equilibrium and Newton is tried again; the result says so.
// The solver owns the workspace of its solves (lib/workspace.h): the modes they are made in and the warning log
// its user counts converged states in (GearboxBench::solve), which accumulates over the solves.
#pragma once

#include <string>
#include <vector>

#include "lib/model.h"

namespace edrive {

struct SteadyStateOptions {
  double rtol = 1e-10;  // step tolerance relative to |y|
  double atol = 1e-10;  // step tolerance per unit nominal
  int max_iterations = 60;
  bool transient_fallback = true;
  double fallback_duration_s = 50.0;  // length of the settling transient
};

struct SteadyStateResult {
  std::vector<double> y;
  int iterations = 0;
  double residual_norm = 0.0;  // max |F_i| scaled by its row's largest Jacobian entry
  bool used_transient_fallback = false;
  std::string note;  // why the fallback was used
};

class SteadyStateSolver {
 public:
  explicit SteadyStateSolver(Model& model, SteadyStateOptions options = {});
  ~SteadyStateSolver();
  SteadyStateSolver(const SteadyStateSolver&) = delete;
  SteadyStateSolver& operator=(const SteadyStateSolver&) = delete;

  SteadyStateResult solve(double t, const std::vector<double>& guess);
  SteadyStateResult solve(double t = 0.0) { return solve(t, model_.start_values()); }

  // Implicit-function theorem at a converged state: dy/dp = -(dF/dy)^-1 dF/dp, one solve per parameter with
  // the factorisation of the converged Jacobian.
  std::vector<double> sensitivity(double t, const std::vector<double>& y, int param);

  Workspace& workspace() { return workspace_; }
  const Workspace& workspace() const { return workspace_; }
  WarningLog& warning_log() { return workspace_.warning_log(); }
  const WarningLog& warning_log() const { return workspace_.warning_log(); }

 private:
  bool newton(double t, std::vector<double>& y, SteadyStateResult& res, std::string& why);
  struct Impl;
  Model& model_;
  SteadyStateOptions options_;
  Workspace workspace_;
  Impl* impl_ = nullptr;
};

}  // namespace edrive
