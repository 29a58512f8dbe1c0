// BENCHMARK BASELINE -- NOT LIBRARY CODE. See hand_coded_chain.h for what this is and the unknown layout.
#include "tests/bench/hand_coded_chain.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "solver/serial_vector_ops.h"

namespace edrive::bench {

namespace {

// Index helpers for the layout documented in the header (node j = 0..n, shaft i = 1..n).
struct Layout {
  int n;
  int size() const { return 2 * n + 3; }
  static int y() { return 0; }
  int w(int j) const { return j == 0 ? 1 : 2 + 2 * (j - 1); }  // node speed (column) = node torque balance (row)
  static int phi(int i) { return 2 + 2 * (i - 1) + 1; }         // deflection = deflection-rate equation
  int tau() const { return 2 + 2 * n; }                          // Fixed reaction torque = zero-speed equation
  // Non-zeros of the Jacobian: y 2, w 3 + 5 (n - 1) + 4, phi 3 n, tau 1.
  long nnz() const { return 8L * n + 5; }
};

struct UserData {
  HandCodedChainSpec spec;
  Layout L;
  int step_on = 0;  // the Step's mode
};

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("hand-coded chain: ") + what + " failed (flag " + std::to_string(flag) + ")");
}

// F(y, y'). Summation order per row follows the framework's component order so the two agree to round-off.
void residual(const HandCodedChainSpec& s, const Layout& L, int step_on, const double* y, const double* yp, double* F) {
  const int n = L.n;
  F[Layout::y()] = y[Layout::y()] - (step_on == 1 ? s.torque : 0.0);
  // Node 0: torque source (-y), inertia J1, shaft 1 flange_a (-tau_1).
  F[L.w(0)] = -y[Layout::y()] + s.J * yp[L.w(0)];
  for (int i = 1; i <= n; ++i) {
    const double w_rel = y[L.w(i)] - y[L.w(i - 1)];
    const double tau = s.c * y[Layout::phi(i)] + s.d * w_rel;
    F[L.w(i - 1)] -= tau;
    F[L.w(i)] = i < n ? tau + s.J * yp[L.w(i)] : tau - y[L.tau()];  // + inertia J(i+1), or - the Fixed's reaction
    F[Layout::phi(i)] = yp[Layout::phi(i)] - w_rel;
  }
  F[L.tau()] = s.T_stab * yp[L.w(n)] + y[L.w(n)];
}

// J = dF/dy + cj dF/dy' in CSC, column by column, row indices ascending.
template <class Index>
void jacobian(const HandCodedChainSpec& s, const Layout& L, double cj, const double* /*y: the chain is linear*/, Index* colptr, Index* rowind,
              double* data) {
  const int n = L.n;
  Index k = 0;
  int col = 0;
  auto put = [&](int row, double v) {
    rowind[k] = row;
    data[k] = v;
    ++k;
  };
  auto next_col = [&]() { colptr[++col] = k; };
  const double d = s.d;
  colptr[0] = 0;

  // Column 0: the step output y.
  put(Layout::y(), 1.0);
  put(L.w(0), -1.0);
  next_col();
  // Column 1: w of node 0.
  put(L.w(0), cj * s.J + d);
  put(L.w(1), -d);
  put(Layout::phi(1), 1.0);
  next_col();
  for (int i = 1; i <= n; ++i) {
    // w of node i: rows node i-1, node i, phi i, [node i+1, phi i+1 | zero-speed row].
    put(L.w(i - 1), -d);
    put(L.w(i), i < n ? d + cj * s.J + d : d);
    put(Layout::phi(i), -1.0);
    if (i < n) {
      put(L.w(i + 1), -d);
      put(Layout::phi(i + 1), 1.0);
    } else {
      put(L.tau(), s.T_stab * cj + 1.0);
    }
    next_col();
    // phi_rel of shaft i.
    put(L.w(i - 1), -s.c);
    put(L.w(i), s.c);
    put(Layout::phi(i), cj);
    next_col();
  }
  // The Fixed's reaction torque.
  put(L.w(n), -1.0);
  next_col();
}

// IDAS callbacks.
int residual_cb(realtype /*t*/, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  const auto& u = *static_cast<const UserData*>(user);
  residual(u.spec, u.L, u.step_on, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  return 0;
}

// IDA zeroes the whole matrix (including the index arrays) before each call, so the structure is written every time.
int jacobian_cb(realtype /*t*/, realtype cj, N_Vector y, N_Vector /*yp*/, N_Vector /*r*/, SUNMatrix J, void* user,
                N_Vector, N_Vector, N_Vector) {
  const auto& u = *static_cast<const UserData*>(user);
  jacobian(u.spec, u.L, cj, N_VGetArrayPointer(y), SUNSparseMatrix_IndexPointers(J), SUNSparseMatrix_IndexValues(J),
           SUNSparseMatrix_Data(J));
  return 0;
}

int roots(realtype t, N_Vector, N_Vector, realtype* g, void* user) {
  g[0] = t - static_cast<const UserData*>(user)->spec.t_step;
  return 0;
}

// SUNDIALS objects of one run, freed in reverse order.
struct Ida {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  ~Ida() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    for (N_Vector v : {y, yp, id, atol})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

int hand_coded_chain_size(int n) { return Layout{n}.size(); }
long hand_coded_chain_nnz(int n) { return Layout{n}.nnz(); }

void hand_coded_chain_residual(const HandCodedChainSpec& spec, int step_on, const double* y, const double* yp, double* F) {
  residual(spec, Layout{spec.n}, step_on, y, yp, F);
}

void hand_coded_chain_jacobian(const HandCodedChainSpec& spec, double cj, const double* y, long long* col_ptr,
                               long long* row_ind, double* data) {
  jacobian(spec, Layout{spec.n}, cj, y, col_ptr, row_ind, data);
}

std::vector<HandCodedUnknown> hand_coded_chain_layout(int n) {
  const Layout L{n};
  std::vector<HandCodedUnknown> out(static_cast<std::size_t>(L.size()));
  auto set = [&](int col, std::string name, double nominal, bool differential) {
    out[static_cast<std::size_t>(col)] = {std::move(name), nominal, differential};
  };
  set(Layout::y(), "chain.torque.y", 10.0, false);
  for (int j = 0; j < n; ++j) set(L.w(j), "chain.J" + std::to_string(j + 1) + ".flange_a.w", 1.0, true);
  set(L.w(n), "chain.housing_mount.flange.w", 1.0, true);
  for (int i = 1; i <= n; ++i) {
    const std::string shaft = "chain.shaft" + std::to_string(i);
    set(Layout::phi(i), shaft + ".phi_rel", 1e-2, true);
  }
  set(L.tau(), "chain.housing_mount.tau", 10.0, false);
  return out;
}

HandCodedChainResult run_hand_coded_chain(const HandCodedChainSpec& spec, const std::vector<double>& output_times) {
  if (spec.n < 1) throw std::runtime_error("hand-coded chain: need n >= 1");
  UserData u{spec, Layout{spec.n}, spec.t_step <= 0.0 ? 1 : 0};
  const int n = u.L.size();
  const auto layout = hand_coded_chain_layout(spec.n);

  Ida m;
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.ctx);
  m.yp = N_VNew_Serial(n, m.ctx);
  m.id = N_VNew_Serial(n, m.ctx);
  m.atol = N_VNew_Serial(n, m.ctx);
  // The same vector kernels as the framework's solver (solver/serial_vector_ops.h), so the comparison measures
  // the framework, not the Debian build's unoptimised N_Vector kernels.
  for (N_Vector v : {m.y, m.yp, m.id, m.atol}) edrive::use_optimised_serial_ops(v);
  double* y = N_VGetArrayPointer(m.y);
  N_VConst(0.0, m.y);
  N_VConst(0.0, m.yp);
  for (int i = 0; i < n; ++i) {
    N_VGetArrayPointer(m.id)[i] = layout[static_cast<std::size_t>(i)].differential ? 1.0 : 0.0;
    N_VGetArrayPointer(m.atol)[i] = spec.atol * layout[static_cast<std::size_t>(i)].nominal;
  }

  m.mem = IDACreate(m.ctx);
  if (m.mem == nullptr) throw std::runtime_error("hand-coded chain: IDACreate failed");
  check(IDAInit(m.mem, residual_cb, 0.0, m.y, m.yp), "IDAInit");
  check(IDASetUserData(m.mem, &u), "IDASetUserData");
  check(IDASVtolerances(m.mem, spec.rtol, m.atol), "IDASVtolerances");
  check(IDASetId(m.mem, m.id), "IDASetId");
  check(IDASetMaxNumSteps(m.mem, spec.max_steps), "IDASetMaxNumSteps");
  m.J = SUNSparseMatrix(n, n, u.L.nnz(), CSC_MAT, m.ctx);
  m.LS = SUNLinSol_KLU(m.y, m.J, m.ctx);
  if (m.J == nullptr || m.LS == nullptr) throw std::runtime_error("hand-coded chain: cannot create KLU");
  check(IDASetLinearSolver(m.mem, m.LS, m.J), "IDASetLinearSolver");
  check(IDASetJacFn(m.mem, jacobian_cb), "IDASetJacFn");
  check(IDARootInit(m.mem, 1, roots), "IDARootInit");
  check(IDASetNoInactiveRootWarn(m.mem), "IDASetNoInactiveRootWarn");

  HandCodedChainResult res;
  auto calc_ic = [&](double t_from, double t_to) {
    const double tout1 = t_to > t_from ? t_to : t_from + 1e-3;
    check(IDACalcIC(m.mem, IDA_YA_YDP_INIT, tout1), "IDACalcIC");
    check(IDAGetConsistentIC(m.mem, m.y, m.yp), "IDAGetConsistentIC");
  };
  auto accumulate_stats = [&]() {
    long v = 0;
    IDAGetNumSteps(m.mem, &v);
    res.steps += v;
    IDAGetNumResEvals(m.mem, &v);
    res.residual_evals += v;
    IDAGetNumJacEvals(m.mem, &v);
    res.jacobian_evals += v;
  };

  calc_ic(0.0, output_times.empty() ? 1.0 : output_times.front());
  res.samples.reserve((output_times.size() + 1) * static_cast<std::size_t>(n));
  res.samples.insert(res.samples.end(), y, y + n);
  double t = 0.0;
  int root_info = 0;
  for (double tout : output_times) {
    while (t < tout) {
      const int flag = IDASolve(m.mem, tout, &t, m.y, m.yp, IDA_NORMAL);
      check(flag, "IDASolve");
      if (flag != IDA_ROOT_RETURN) break;
      check(IDAGetRootInfo(m.mem, &root_info), "IDAGetRootInfo");
      ++res.events;
      const int next = root_info > 0 ? 1 : 0;  // Step::update_modes
      if (next != u.step_on) {
        u.step_on = next;
        accumulate_stats();  // IDAReInit resets the counters
        check(IDAReInit(m.mem, t, m.y, m.yp), "IDAReInit");
        calc_ic(t, tout);
      }
    }
    res.samples.insert(res.samples.end(), y, y + n);
  }
  accumulate_stats();
  res.y_final.assign(y, y + n);
  return res;
}

}  // namespace edrive::bench
