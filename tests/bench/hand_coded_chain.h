// BENCHMARK BASELINE -- NOT LIBRARY CODE.
//
// The torsional chain of models/examples/torsional_chain.{h,cpp} (with meter_energy = false) written by hand
// as a direct SUNDIALS IDAS + KLU program: a hand-coded residual and a hand-coded sparse CSC Jacobian, no
// components, no dual numbers, no gather/scatter. It solves exactly the system the framework assembles for
// that model -- the same unknowns in the same order, the same equations in the same rows, the same
// differential/algebraic ids, the same per-unknown absolute tolerances (atol * nominal), the same step
// event (a root function t - t_step with a discrete mode, IDAReInit + IDACalcIC after the switch) and the
// same output grid -- so the wall-time ratio framework / baseline measures the framework's overhead alone.
//
// Layout for n inertias (node j = 0..n: node 0..n-1 are the inertias J1..Jn, node n is the housing
// mount; shaft i = 1..n joins node i-1 to node i):
//   col/row 0                  : torque.y (step output)          | "torque.y output"
//   col/row 1                  : w of node 0 (J1)                | torque balance at node 0
//   col/row 2 + 2(i-1)         : w of node i                     | torque balance at node i
//   col/row 2 + 2(i-1) + 1     : shaft i phi_rel                 | shaft i deflection rate
//   col/row 2 + 2n             : housing_mount.tau               | housing_mount zero speed (T_stab w' + w = 0)
// (the spring-dampers' heat ports are unconnected: the framework's assembly eliminates their implicit
// fixed-temperature sinks, so the dissipated heat is no unknown of the system, nor of this baseline).
#pragma once

#include <string>
#include <vector>

namespace edrive::bench {

struct HandCodedChainSpec {
  int n = 100;                 // number of inertias
  double J = 0.01;             // kg m^2, each inertia
  double c = 1e4;              // N m/rad, each spring
  double d = 1.0;              // N m s/rad, each damper
  double torque = 10.0;        // N m, step height (offset 0)
  double t_step = 0.01;        // s
  double T_stab = 1e-3;        // s, Fixed's drift stabilisation time constant
  double rtol = 1e-6;          // = TransientOptions default
  double atol = 1e-8;          // per unit of nominal, = TransientOptions default
  long max_steps = 500000;     // per output interval, = TransientOptions default
};

struct HandCodedChainResult {
  std::vector<double> y_final;  // state at the last output time
  std::vector<double> samples;  // row-major: (1 + output times) x size, like edrive::Result
  long steps = 0;
  long residual_evals = 0;
  long jacobian_evals = 0;
  int events = 0;
};

// Number of unknowns (= equations): 2 n + 3.
int hand_coded_chain_size(int n);
// The framework's name, nominal and differential flag of each unknown of the layout above (used once, untimed,
// to check the baseline really has the framework's layout).
struct HandCodedUnknown {
  std::string name;
  double nominal;
  bool differential;
};
std::vector<HandCodedUnknown> hand_coded_chain_layout(int n);

// The hand-coded residual F(y, y') for the given step mode (0 off, 1 on), and the hand-coded Jacobian
// dF/dy + cj dF/dy' written as a complete CSC matrix (col_ptr: size + 1, row_ind/data: hand_coded_chain_nnz) --
// exactly what the IDAS callbacks of run_hand_coded_chain evaluate (exposed for the per-call benchmarks).
long hand_coded_chain_nnz(int n);
void hand_coded_chain_residual(const HandCodedChainSpec& spec, int step_on, const double* y, const double* yp, double* F);
void hand_coded_chain_jacobian(const HandCodedChainSpec& spec, double cj, const double* y, long long* col_ptr,
                               long long* row_ind, double* data);

// Integrates from t = 0 to the output times (strictly increasing, > 0). Throws std::runtime_error on failure.
HandCodedChainResult run_hand_coded_chain(const HandCodedChainSpec& spec, const std::vector<double>& output_times);

}  // namespace edrive::bench
