#include "solver/transient_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "lib/error.h"
#include "solver/serial_vector_ops.h"

namespace edrive {

namespace {

// Forward sensitivities: the pieces of the exact sensitivity residual F_y s + F_y' s' + F_p, cached per state.
// IDAS asks for all Ns residuals in one call, and in the staggered corrector several times at the same
// (t, y, y'), so F_y, F_y' (CSC data on the fixed Jacobian pattern) and dF/dp_j are evaluated once per state.
// IDAS's own parameter array p is not used (IDASetSensParams gets p = NULL): our residual derivative is exact
// from dual numbers, there is no difference quotient that would perturb p. The model reads its parameters
// from its ParameterSet; pbar only scales the sensitivity tolerances (see SensitivityOptions).
struct SensitivityData {
  // F_y' = (J(cj = c) - J(cj = 0)) / c. A large power of two keeps the cancellation against F_y small where
  // both are non-zero in one entry (relative error ~ eps (1 + |F_y| / (c |F_y'|))); division by 2^k is exact.
  static constexpr double kCj = 1048576.0;  // 2^20

  std::vector<int> params;  // global parameter indices
  int n = 0;
  bool valid = false;
  double t = 0.0;
  std::vector<double> y, yp;      // state of the cached values
  std::vector<double> Fy, Fyp;    // CSC data (jacobian_pattern())
  std::vector<double> Fp;         // Ns x n, dF/dp_j
  long calls = 0, evaluations = 0;

  void update(const Model& model, double tt, const double* yy, const double* yyp) {
    const auto nn = static_cast<std::size_t>(n);
    if (valid && tt == t && std::equal(yy, yy + nn, y.begin()) && std::equal(yyp, yyp + nn, yp.begin())) return;
    valid = false;
    model.jacobian(tt, yy, yyp, 0.0, Fy.data());
    model.jacobian(tt, yy, yyp, kCj, Fyp.data());
    for (std::size_t k = 0; k < Fy.size(); ++k) Fyp[k] = (Fyp[k] - Fy[k]) / kCj;
    for (std::size_t j = 0; j < params.size(); ++j) model.residual_param_derivative(tt, yy, yyp, params[j], Fp.data() + j * nn);
    t = tt;
    y.assign(yy, yy + nn);
    yp.assign(yyp, yyp + nn);
    valid = true;
    ++evaluations;
  }
};

struct Callbacks {
  const Model* model = nullptr;
  std::exception_ptr error;
  std::string ida_message;
  std::vector<double> F;
  SensitivityData* sens = nullptr;  // null: no sensitivities
};

int residual_cb(realtype t, N_Vector y, N_Vector yp, N_Vector rr, void* user) {
  auto* cb = static_cast<Callbacks*>(user);
  try {
    const int n = cb->model->size();
    double* r = N_VGetArrayPointer(rr);
    cb->model->residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), r);
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(r[i])) return 1;  // recoverable: IDA retries with a smaller step
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int jacobian_cb(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector /*r*/, SUNMatrix J, void* user,
                N_Vector, N_Vector, N_Vector) {
  auto* cb = static_cast<Callbacks*>(user);
  try {
    const SparsePattern& p = cb->model->jacobian_pattern();
    sunindextype* colptr = SUNSparseMatrix_IndexPointers(J);
    sunindextype* rowind = SUNSparseMatrix_IndexValues(J);
    std::copy(p.col_ptr.begin(), p.col_ptr.end(), colptr);
    std::copy(p.row_ind.begin(), p.row_ind.end(), rowind);
    double* data = SUNSparseMatrix_Data(J);
    cb->model->jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj, data);
    for (std::int64_t k = 0; k < p.nnz(); ++k)
      if (!std::isfinite(data[k])) return 1;
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

// resS_j = F_y s_j + F_y' s_j' + dF/dp_j for all j.
int sens_residual_cb(int Ns, realtype t, N_Vector y, N_Vector yp, N_Vector /*r*/, N_Vector* yS, N_Vector* ypS,
                     N_Vector* resS, void* user, N_Vector, N_Vector, N_Vector) {
  auto* cb = static_cast<Callbacks*>(user);
  try {
    SensitivityData& sd = *cb->sens;
    ++sd.calls;
    sd.update(*cb->model, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));
    const SparsePattern& p = cb->model->jacobian_pattern();
    const auto n = static_cast<std::size_t>(sd.n);
    for (int j = 0; j < Ns; ++j) {
      const double* s = N_VGetArrayPointer(yS[j]);
      const double* sp = N_VGetArrayPointer(ypS[j]);
      double* r = N_VGetArrayPointer(resS[j]);
      std::copy(sd.Fp.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j) * n),
                sd.Fp.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j + 1) * n), r);
      for (int c = 0; c < p.n_cols; ++c) {
        const double sc = s[c], spc = sp[c];
        for (auto k = p.col_ptr[static_cast<std::size_t>(c)]; k < p.col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          r[p.row_ind[kk]] += sd.Fy[kk] * sc + sd.Fyp[kk] * spc;
        }
      }
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(r[i])) return 1;  // recoverable
    }
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int root_cb(realtype t, N_Vector y, N_Vector yp, realtype* g, void* user) {
  auto* cb = static_cast<Callbacks*>(user);
  try {
    cb->model->zero_crossings(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

// Switches of one instant that the event iteration undid (a lock released at once: Backward -> Stuck -> Backward)
// are no switch: the mode it settled at is the one it had. Right after a break-away at loose tolerances, noise
// of w_rel around zero can make IDAS locate such a lock. A slide-through (Forward -> Stuck -> Backward) stays.
void drop_round_trips(EventRecord& ev) {
  auto same = [](const ModeChange& a, const ModeChange& b) { return a.component == b.component && a.mode == b.mode; };
  std::vector<ModeChange> kept;
  for (const ModeChange& mc : ev.changes) {
    const auto first = std::find_if(ev.changes.begin(), ev.changes.end(), [&](const ModeChange& o) { return same(o, mc); });
    const auto last = std::find_if(ev.changes.rbegin(), ev.changes.rend(), [&](const ModeChange& o) { return same(o, mc); });
    if (first->from != last->to) kept.push_back(mc);
  }
  if (kept.size() == ev.changes.size()) return;
  ev.changes = std::move(kept);
  ev.components.clear();
  for (const ModeChange& mc : ev.changes) ev.components.push_back(mc.component);
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* user) {
  auto* cb = static_cast<Callbacks*>(user);
  cb->ida_message = fmt::format("{}/{}: {}", module, function, msg);
}

}  // namespace

struct TransientSolver::Impl {
  SUNContext ctx = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  Callbacks cb;
  SensitivityData sens;
  int Ns = 0;
  N_Vector* yS = nullptr;
  N_Vector* ypS = nullptr;

  ~Impl() {
    if (ida) IDAFree(&ida);
    if (yS) N_VDestroyVectorArray(yS, Ns);
    if (ypS) N_VDestroyVectorArray(ypS, Ns);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    for (N_Vector v : {y, yp, id, atol})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

TransientSolver::TransientSolver(Model& model, TransientOptions options) : model_(model), options_(options) {
  if (!model_.assembled()) model_.assemble();
}

TransientSolver::~TransientSolver() = default;

std::vector<double> TransientSolver::grid(double t0, double stop, double interval) {
  if (!(interval > 0.0) || !(stop > t0)) throw InputError(fmt::format("output grid: need stop > start and interval > 0 (got start {}, stop {}, interval {})", t0, stop, interval));
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor((stop - t0) / interval + 1e-9));
  for (long k = 1; k <= n; ++k) out.push_back(t0 + static_cast<double>(k) * interval);
  if (out.empty() || out.back() < stop - 1e-12 * std::max(1.0, std::abs(stop))) out.push_back(stop);
  return out;
}

void TransientSolver::enable_sensitivities(std::vector<int> param_indices, SensitivityOptions options) {
  const ParameterSet& ps = model_.parameters();
  if (param_indices.empty()) throw ModelError("enable_sensitivities: no parameters given (use disable_sensitivities())");
  for (std::size_t j = 0; j < param_indices.size(); ++j) {
    const int p = param_indices[j];
    if (p < 0 || static_cast<std::size_t>(p) >= ps.size())
      throw ModelError(fmt::format("enable_sensitivities: parameter index {} (entry {}) is out of range: model '{}' has {} parameters",
                                   p, j, model_.name(), ps.size()));
    for (std::size_t k = 0; k < j; ++k)
      if (param_indices[k] == p)
        throw ModelError(fmt::format("enable_sensitivities: parameter '{}' is listed twice (entries {} and {})", ps.info(p).name, k, j));
  }
  const std::size_t n = static_cast<std::size_t>(model_.size());
  if (!options.initial.empty()) {
    if (options.initial.size() != param_indices.size())
      throw ModelError(fmt::format("enable_sensitivities: {} initial sensitivity vectors for {} parameters", options.initial.size(),
                                   param_indices.size()));
    for (std::size_t j = 0; j < param_indices.size(); ++j)
      if (options.initial[j].size() != n)
        throw ModelError(fmt::format("enable_sensitivities: initial sensitivity for parameter '{}' has size {}, model has {} unknowns",
                                     ps.info(param_indices[j]).name, options.initial[j].size(), n));
  }
  sens_params_ = std::move(param_indices);
  sens_options_ = std::move(options);
}

void TransientSolver::enable_sensitivities(const std::vector<std::string>& param_names, SensitivityOptions options) {
  const ParameterSet& ps = model_.parameters();
  std::vector<int> idx;
  idx.reserve(param_names.size());
  for (const std::string& name : param_names) {
    if (!ps.contains(name)) {
      // Suggest the parameters of the same component (the part before the last '.').
      const auto dot = name.rfind('.');
      const std::string prefix = dot == std::string::npos ? std::string() : name.substr(0, dot + 1);
      std::vector<std::string> close;
      for (std::size_t i = 0; i < ps.size() && close.size() < 8; ++i) {
        const std::string& other = ps.info(static_cast<int>(i)).name;
        if (!prefix.empty() && other.compare(0, prefix.size(), prefix) == 0) close.push_back(other);
      }
      throw ModelError(fmt::format("enable_sensitivities: model '{}' has no parameter '{}'{}", model_.name(), name,
                                   close.empty() ? std::string() : fmt::format(" (parameters of that component: {})", fmt::join(close, ", "))));
    }
    idx.push_back(ps.index_of(name));
  }
  enable_sensitivities(std::move(idx), std::move(options));
}

void TransientSolver::disable_sensitivities() {
  sens_params_.clear();
  sens_options_ = {};
  sens_result_ = {};
}

Result TransientSolver::simulate(double t0, const std::vector<double>& output_times) {
  return simulate(t0, output_times, model_.start_values(), std::vector<double>(static_cast<std::size_t>(model_.size()), 0.0));
}

namespace {

// IDAGetReturnFlagName allocates its result.
std::string flag_name(int flag) {
  char* c = IDAGetReturnFlagName(flag);
  std::string out = c ? c : fmt::format("flag {}", flag);
  std::free(c);
  return out;
}

void check(int flag, const char* what) {
  if (flag < 0) throw SolverError(fmt::format("SUNDIALS call {} failed: {} (flag {})", what, flag_name(flag), flag));
}

// Builds the failure message: time, the equation with the largest weighted residual, the variables with the
// largest weighted local error.
std::string describe_failure(const Model& model, void* ida, Callbacks& cb, int flag, double t_requested) {
  const int n = model.size();
  double t_cur = t_requested;
  IDAGetCurrentTime(ida, &t_cur);
  N_Vector ycur = nullptr, ypcur = nullptr;
  IDAGetCurrentY(ida, &ycur);
  IDAGetCurrentYp(ida, &ypcur);
  std::string msg = fmt::format("IDA failed at t = {:.9g} s: {}", t_cur, flag_name(flag));
  if (!cb.ida_message.empty()) msg += " (" + cb.ida_message + ")";
  if (ycur == nullptr || ypcur == nullptr || n == 0) return msg;
  N_Vector ewt = N_VClone(ycur), ele = N_VClone(ycur);
  IDAGetErrWeights(ida, ewt);
  const bool have_ele = IDAGetEstLocalErrors(ida, ele) >= 0;
  std::vector<double> F(static_cast<std::size_t>(n));
  try {
    model.residual(t_cur, N_VGetArrayPointer(ycur), N_VGetArrayPointer(ypcur), F.data());
    const double* w = N_VGetArrayPointer(ewt);
    int worst = 0;
    double worst_val = -1.0;
    const auto& match = model.matching();
    for (int i = 0; i < n; ++i) {
      const int col = match.empty() || match[static_cast<std::size_t>(i)] < 0 ? i : match[static_cast<std::size_t>(i)];
      const double v = std::isfinite(F[static_cast<std::size_t>(i)]) ? std::abs(F[static_cast<std::size_t>(i)]) * w[col] : INFINITY;
      if (v > worst_val) { worst_val = v; worst = i; }
    }
    msg += fmt::format("; largest weighted residual: equation '{}' (F = {:.3g})", model.equations()[static_cast<std::size_t>(worst)].name,
                       F[static_cast<std::size_t>(worst)]);
  } catch (const std::exception& e) {
    msg += std::string("; residual evaluation failed: ") + e.what();
  }
  if (have_ele) {
    const double* w = N_VGetArrayPointer(ewt);
    const double* e = N_VGetArrayPointer(ele);
    std::vector<int> idx(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::abs(e[a] * w[a]) > std::abs(e[b] * w[b]); });
    msg += "; largest error weights:";
    for (int k = 0; k < std::min(n, 3); ++k) {
      const int i = idx[static_cast<std::size_t>(k)];
      msg += fmt::format(" {} ({:.3g}, value {:.6g})", model.unknowns()[static_cast<std::size_t>(i)].name, std::abs(e[i] * w[i]),
                         N_VGetArrayPointer(ycur)[i]);
    }
  }
  N_VDestroy(ewt);
  N_VDestroy(ele);
  return msg;
}

}  // namespace

Result TransientSolver::simulate(double t0, const std::vector<double>& output_times, std::vector<double> y0,
                                 std::vector<double> yp0) {
  const int n = model_.size();
  if (static_cast<int>(y0.size()) != n || static_cast<int>(yp0.size()) != n)
    throw SolverError(fmt::format("initial vectors have size {} / {}, model has {} unknowns", y0.size(), yp0.size(), n));
  for (std::size_t k = 0; k < output_times.size(); ++k) {
    const double prev = k == 0 ? t0 : output_times[k - 1];
    if (!(output_times[k] > prev)) throw InputError(fmt::format("output times must be strictly increasing after t0 = {} (entry {} = {})", t0, k, output_times[k]));
  }
  // A run starts from the declared initial modes (a previous run may have left them switched).
  model_.reset_modes();
  Impl m;
  m.cb.model = &model_;
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.ctx);
  m.yp = N_VNew_Serial(n, m.ctx);
  m.id = N_VNew_Serial(n, m.ctx);
  m.atol = N_VNew_Serial(n, m.ctx);
  // The library's serial kernels are built without optimisation (solver/serial_vector_ops.h); IDAS clones its
  // work vectors from y, so these four cover every vector of the run.
  for (N_Vector v : {m.y, m.yp, m.id, m.atol}) {
    if (v == nullptr) throw SolverError(fmt::format("cannot allocate the solver's vectors ({} unknowns)", n));
    use_optimised_serial_ops(v);
  }
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y));
  std::copy(yp0.begin(), yp0.end(), N_VGetArrayPointer(m.yp));
  const auto ids = model_.differential_ids();
  std::copy(ids.begin(), ids.end(), N_VGetArrayPointer(m.id));
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.atol)[i] = options_.atol * model_.unknowns()[static_cast<std::size_t>(i)].nominal;
  for (const auto& [unit, tol] : options_.unit_absolute_tolerances) {
    if (!(tol > 0.0) || !std::isfinite(tol))
      throw ModelError(fmt::format("absolute tolerance for unit '{}' must be positive and finite, got {}", unit, tol));
    for (int i = 0; i < n; ++i)
      if (model_.unknowns()[static_cast<std::size_t>(i)].unit == unit) N_VGetArrayPointer(m.atol)[i] = tol;
  }
  for (const auto& [name, tol] : options_.absolute_tolerances) {
    const auto& us = model_.unknowns();
    const auto it = std::find_if(us.begin(), us.end(), [&](const auto& u) { return u.name == name; });
    if (it == us.end()) throw ModelError(fmt::format("absolute tolerance for '{}': model '{}' has no such unknown", name, model_.name()));
    if (!(tol > 0.0) || !std::isfinite(tol))
      throw ModelError(fmt::format("absolute tolerance for '{}' must be positive and finite, got {}", name, tol));
    N_VGetArrayPointer(m.atol)[it - us.begin()] = tol;
  }

  m.ida = IDACreate(m.ctx);
  if (m.ida == nullptr) throw SolverError("IDACreate failed");
  check(IDASetErrHandlerFn(m.ida, error_handler, &m.cb), "IDASetErrHandlerFn");
  check(IDAInit(m.ida, residual_cb, t0, m.y, m.yp), "IDAInit");
  check(IDASetUserData(m.ida, &m.cb), "IDASetUserData");
  check(IDASVtolerances(m.ida, options_.rtol, m.atol), "IDASVtolerances");
  check(IDASetId(m.ida, m.id), "IDASetId");
  check(IDASetMaxNumSteps(m.ida, options_.max_steps), "IDASetMaxNumSteps");
  if (options_.max_step > 0.0) check(IDASetMaxStep(m.ida, options_.max_step), "IDASetMaxStep");
  if (options_.max_order > 0) check(IDASetMaxOrd(m.ida, options_.max_order), "IDASetMaxOrd");
  if (options_.suppress_algebraic_error_test) check(IDASetSuppressAlg(m.ida, SUNTRUE), "IDASetSuppressAlg");
  const SparsePattern& pat = model_.jacobian_pattern();
  m.J = SUNSparseMatrix(n, n, pat.nnz(), CSC_MAT, m.ctx);
  m.LS = SUNLinSol_KLU(m.y, m.J, m.ctx);
  if (m.J == nullptr || m.LS == nullptr) throw SolverError("cannot create the KLU linear solver");
  check(IDASetLinearSolver(m.ida, m.LS, m.J), "IDASetLinearSolver");
  check(IDASetJacFn(m.ida, jacobian_cb), "IDASetJacFn");
  const int nroots = model_.num_zero_crossings();
  if (nroots > 0) {
    check(IDARootInit(m.ida, nroots, root_cb), "IDARootInit");
    check(IDASetNoInactiveRootWarn(m.ida), "IDASetNoInactiveRootWarn");
  }

  // Forward sensitivities (opt-in: nothing of this runs without enable_sensitivities()).
  const int Ns = static_cast<int>(sens_params_.size());
  const int ism = sens_options_.staggered ? IDA_STAGGERED : IDA_SIMULTANEOUS;
  if (Ns > 0) {
    const ParameterSet& ps = model_.parameters();
    std::vector<std::string> pnames;
    for (int p : sens_params_) pnames.push_back(ps.info(p).name);
    std::vector<std::string> unames;
    for (const auto& u : model_.unknowns()) unames.push_back(u.name);
    sens_result_ = SensitivityResult(std::move(unames), sens_params_, std::move(pnames));
    m.sens.params = sens_params_;
    m.sens.n = n;
    m.sens.Fy.assign(static_cast<std::size_t>(pat.nnz()), 0.0);
    m.sens.Fyp.assign(static_cast<std::size_t>(pat.nnz()), 0.0);
    m.sens.Fp.assign(static_cast<std::size_t>(Ns) * static_cast<std::size_t>(n), 0.0);
    m.cb.sens = &m.sens;
    m.Ns = Ns;
    m.yS = N_VCloneVectorArray(Ns, m.y);
    m.ypS = N_VCloneVectorArray(Ns, m.y);
    if (m.yS == nullptr || m.ypS == nullptr) throw SolverError("cannot allocate the sensitivity vectors");
    for (int j = 0; j < Ns; ++j) {
      double* s = N_VGetArrayPointer(m.yS[j]);
      if (sens_options_.initial.empty()) std::fill(s, s + n, 0.0);
      else std::copy(sens_options_.initial[static_cast<std::size_t>(j)].begin(), sens_options_.initial[static_cast<std::size_t>(j)].end(), s);
      N_VConst(0.0, m.ypS[j]);
    }
    auto check_sens = [&](int flag, const char* what) {
      if (flag < 0)
        throw SolverError(fmt::format("{} failed for the sensitivities with respect to {}: {} (flag {}){}", what, fmt::join(sens_result_.parameter_names(), ", "),
                                      flag_name(flag), flag, m.cb.ida_message.empty() ? std::string() : " (" + m.cb.ida_message + ")"));
    };
    // The user data of the sensitivity residual is the one set by IDASetUserData above.
    check_sens(IDASensInit(m.ida, Ns, ism, sens_residual_cb, m.yS, m.ypS), "IDASensInit");
    check_sens(IDASensEEtolerances(m.ida), "IDASensEEtolerances");
    std::vector<double> pbar(static_cast<std::size_t>(Ns));
    for (int j = 0; j < Ns; ++j) {
      const double v = std::abs(ps.value(sens_params_[static_cast<std::size_t>(j)]));
      pbar[static_cast<std::size_t>(j)] = v > 0.0 && std::isfinite(v) ? v : 1.0;
    }
    // p = NULL: IDAS's parameter array is not used (exact sensitivity residual); pbar scales the tolerances only.
    check_sens(IDASetSensParams(m.ida, nullptr, pbar.data(), nullptr), "IDASetSensParams");
    check_sens(IDASetSensErrCon(m.ida, sens_options_.error_control ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
  } else {
    sens_result_ = {};
  }
  std::vector<const double*> sens_ptrs(static_cast<std::size_t>(Ns));
  auto record_sens = [&](double t_rec) {
    for (int j = 0; j < Ns; ++j) sens_ptrs[static_cast<std::size_t>(j)] = N_VGetArrayPointer(m.yS[j]);
    sens_result_.append(t_rec, sens_ptrs.data());
  };

  auto rethrow_callback_error = [&]() {
    if (m.cb.error) {
      auto e = m.cb.error;
      m.cb.error = nullptr;
      std::rethrow_exception(e);
    }
  };
  // IDAReInit resets SUNDIALS' counters: they are added to the result before every restart and at the end.
  auto accumulate_stats_into = [&](Result& r) {
    long v = 0;
    IDAGetNumSteps(m.ida, &v); r.stats.steps += v;
    IDAGetNumResEvals(m.ida, &v); r.stats.residual_evals += v;
    IDAGetNumJacEvals(m.ida, &v); r.stats.jacobian_evals += v;
    IDAGetNumNonlinSolvIters(m.ida, &v); r.stats.nonlinear_iters += v;
    IDAGetNumErrTestFails(m.ida, &v); r.stats.error_test_fails += v;
    if (Ns > 0) {  // IDASensReInit resets these
      if (IDAGetSensNumErrTestFails(m.ida, &v) >= 0) sens_result_.stats.error_test_fails += v;
      if (IDAGetSensNumNonlinSolvIters(m.ida, &v) >= 0) sens_result_.stats.nonlinear_iters += v;
    }
  };
  double t_next_out = output_times.empty() ? t0 + 1.0 : output_times.front();
  // `always`: also when compute_initial_conditions is off (a corrector restart needs the consistent values).
  // `why`: what the initialisation is for, named in the error (the start, an event, a restart).
  auto calc_ic = [&](double t_from, double t_to, const char* why, bool always = false) {
    if (!options_.compute_initial_conditions && !always) return;
    const double tout1 = t_to > t_from ? t_to : t_from + 1e-3;
    const int flag = IDACalcIC(m.ida, IDA_YA_YDP_INIT, tout1);
    rethrow_callback_error();
    if (flag < 0) {
      std::string msg = fmt::format("consistent initialisation (IDACalcIC, {}) failed at t = {} s: {}", why, t_from, flag_name(flag));
      if (!m.cb.ida_message.empty()) msg += " (" + m.cb.ida_message + ")";
      std::vector<double> F(static_cast<std::size_t>(n));
      model_.residual(t_from, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp), F.data());
      int worst = 0;
      for (int i = 1; i < n; ++i)
        if (!(std::abs(F[static_cast<std::size_t>(i)]) <= std::abs(F[static_cast<std::size_t>(worst)]))) worst = i;
      if (n > 0) msg += fmt::format("; largest residual at the start values: equation '{}' (F = {:.3g})", model_.equations()[static_cast<std::size_t>(worst)].name, F[static_cast<std::size_t>(worst)]);
      throw SolverError(msg);
    }
    check(IDAGetConsistentIC(m.ida, m.y, m.yp), "IDAGetConsistentIC");
    if (Ns > 0) check(IDAGetSensConsistentIC(m.ida, m.yS, m.ypS), "IDAGetSensConsistentIC");
  };

  calc_ic(t0, t_next_out, "at the start");
  Result result(model_);
  double last_start_t = t0;              // time of the last (re)start of IDAS
  bool algebraic_test_relaxed = false;   // see the IDA_ERR_FAIL recovery below
  auto reinit_ida = [&](double t_at) {
    accumulate_stats_into(result);
    check(IDAReInit(m.ida, t_at, m.y, m.yp), "IDAReInit");
    last_start_t = t_at;
    if (Ns > 0) {
      // Continuous s through the restart; IDACalcIC makes its algebraic part consistent. At an event the jump of s
      // from dt_event/dp is not included (see enable_sensitivities()).
      m.sens.valid = false;  // the Jacobian depends on the modes
      check(IDASensReInit(m.ida, ism, m.yS, m.ypS), "IDASensReInit");
    }
  };
  // Event iteration (Modelica's semantics): re-check every component's modes at the re-initialised state and
  // re-initialise again until none changes. `changed` holds the switches already made (by the located roots).
  // `before`: the modes before those switches.
  // `direction`: the roots located at this instant (nullptr: none).
  auto iterate_modes = [&](double t_at, double t_to, std::vector<int> before, std::vector<const Component*> changed,
                           const int* direction, EventRecord& ev, const char* why, bool always_ic) {
    for (int pass = 0; !changed.empty(); ++pass) {
      if (pass >= options_.max_event_iterations) {
        std::vector<std::string> names;
        for (const Component* c : changed) names.push_back(c->name());
        throw SolverError(fmt::format("event iteration at t = {:.9g} s did not settle after {} re-initialisations: {} "
                                      "still switch ({}); check the switching conditions",
                                      t_at, options_.max_event_iterations, fmt::join(names, ", "), why));
      }
      for (const Component* c : changed) ev.components.push_back(c->name());
      for (auto& mc : model_.mode_changes_since(before)) ev.changes.push_back(std::move(mc));
      reinit_ida(t_at);
      calc_ic(t_at, t_to, why, always_ic);
      ++result.stats.reinitialisations;
      before = model_.modes();
      changed = model_.recheck_modes(t_at, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp), direction);
    }
    drop_round_trips(ev);
  };
  {
    // Modes consistent with the initial state (Modelica's initial event iteration).
    EventRecord ev;
    ev.time = t0;
    ev.root = "initial event iteration";
    std::vector<int> before = model_.modes();
    auto changed = model_.recheck_modes(t0, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp), nullptr);
    iterate_modes(t0, t_next_out, std::move(before), std::move(changed), nullptr, ev, "initial event iteration", false);
    if (!ev.components.empty()) result.events.push_back(std::move(ev));
  }
  y0_consistent_.assign(N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.y) + n);
  yp0_consistent_.assign(N_VGetArrayPointer(m.yp), N_VGetArrayPointer(m.yp) + n);

  result.reserve(output_times.size() + 1);
  result.append(t0, N_VGetArrayPointer(m.y));
  if (Ns > 0) record_sens(t0);
  std::deque<double> recent_events;
  double last_restart_t = -INFINITY;
  std::vector<int> roots(static_cast<std::size_t>(std::max(nroots, 1)));
  double t = t0;
  for (double tout : output_times) {
    while (t < tout) {
      if (tout - t <= 16.0 * std::numeric_limits<double>::epsilon() * (std::abs(t) + std::abs(tout))) {
        // An event or restart sits on the output time to within rounding: IDAS cannot start a step that short
        // ("tout too close to t0"); the state at tout is the re-initialised state.
        t = tout;
        break;
      }
      const int flag = IDASolve(m.ida, tout, &t, m.y, m.yp, IDA_NORMAL);
      rethrow_callback_error();
      if (flag == IDA_CONV_FAIL && result.stats.corrector_restarts < options_.max_corrector_restarts) {
        // Restart from the last accepted step t_n: y_n and y'_n from IDAS's history (its interpolant at t_n; the
        // failed step's iterates are discarded), then consistent algebraic unknowns and derivatives.
        double t_n = t;
        check(IDAGetCurrentTime(m.ida, &t_n), "IDAGetCurrentTime");
        if (t_n <= last_restart_t) {
          throw SolverError(describe_failure(model_, m.ida, m.cb, flag, tout) +
                            fmt::format("; a restart from t = {:.9g} s did not get past it", t_n));
        }
        last_restart_t = t_n;
        check(IDAGetDky(m.ida, t_n, 0, m.y), "IDAGetDky");
        // y'_n: the interpolant's slope; before the first step of a (re)start there is none (IDA_BAD_K) and
        // the last y' stays. IDACalcIC recomputes the differential derivatives anyway (it is a start guess).
        if (IDAGetDky(m.ida, t_n, 1, m.yp) < 0) {
          N_Vector yp_cur = nullptr;
          if (IDAGetCurrentYp(m.ida, &yp_cur) >= 0 && yp_cur != nullptr) N_VScale(1.0, yp_cur, m.yp);
        }
        if (Ns > 0) {
          check(IDAGetSensDky(m.ida, t_n, 0, m.yS), "IDAGetSensDky");
          if (IDAGetSensDky(m.ida, t_n, 1, m.ypS) < 0)
            for (int j = 0; j < Ns; ++j) N_VConst(0.0, m.ypS[j]);  // a start guess, as above
        }
        ++result.stats.corrector_restarts;
        EventRecord ev;
        ev.time = t_n;
        ev.root = "corrector failure: restarted with consistent algebraic unknowns";
        reinit_ida(t_n);
        calc_ic(t_n, tout, "restart after a corrector failure", true);
        // The consistent algebraic part may put a switching condition across its threshold.
        std::vector<int> before = model_.modes();
        auto changed = model_.recheck_modes(t_n, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp), nullptr);
        iterate_modes(t_n, tout, std::move(before), std::move(changed), nullptr, ev, "event iteration after a corrector restart", true);
        result.events.push_back(std::move(ev));
        t = t_n;
        continue;
      }
      if (flag == IDA_ERR_FAIL && t == last_start_t && !options_.suppress_algebraic_error_test && !algebraic_test_relaxed) {
        // The error test failed on the first step of a (re)start, down to IDAS's minimum step. IDACalcIC leaves the
        // derivatives of algebraic unknowns at their guesses (0), so an algebraic unknown that moves from the start
        // (a sine output) fails the test at every step size. Restart with the algebraic unknowns out of the error
        // test (sound for index-1 DAEs: they follow the differential ones) until this output time; once IDAS has a
        // history the test includes them again.
        reinit_ida(t);
        check(IDASetSuppressAlg(m.ida, SUNTRUE), "IDASetSuppressAlg");
        algebraic_test_relaxed = true;
        ++result.stats.algebraic_test_relaxations;
        continue;
      }
      if (flag < 0) throw SolverError(describe_failure(model_, m.ida, m.cb, flag, tout));
      if (algebraic_test_relaxed && t > last_start_t) {
        check(IDASetSuppressAlg(m.ida, SUNFALSE), "IDASetSuppressAlg");
        algebraic_test_relaxed = false;
      }
      if (flag != IDA_ROOT_RETURN) break;
      check(IDAGetRootInfo(m.ida, roots.data()), "IDAGetRootInfo");
      if (Ns > 0) {
        // s and s' at the event (before the modes change; they are the start values of the next segment).
        double t_s = t;
        check(IDAGetSens(m.ida, &t_s, m.yS), "IDAGetSens");
        check(IDAGetSensDky(m.ida, t, 1, m.ypS), "IDAGetSensDky");
      }
      std::vector<int> before = model_.modes();
      auto changed = model_.update_modes(t, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp), roots.data());
      ++result.stats.events;
      EventRecord ev;
      ev.time = t;
      for (int k = 0; k < nroots; ++k)
        if (roots[static_cast<std::size_t>(k)] != 0) ev.root += (ev.root.empty() ? "" : ", ") + model_.zero_crossing_name(k);
      if (!changed.empty()) {
        // Chattering guard: too many mode changes in a tiny window means the model switches without progress.
        recent_events.push_back(t);
        while (!recent_events.empty() && recent_events.front() < t - options_.chatter_window_s) recent_events.pop_front();
        if (static_cast<int>(recent_events.size()) > options_.chatter_max_events) {
          throw SolverError(fmt::format("chattering: {} mode changes within {} s at t = {:.9g} s ({}); add hysteresis "
                                        "or check the switching condition",
                                        recent_events.size(), options_.chatter_window_s, t, ev.root));
        }
        iterate_modes(t, tout, std::move(before), std::move(changed), roots.data(), ev, "after a mode event", false);
      } else {
        // No mode changed: restart IDAS anyway, so its root search begins afresh from this point. A root function
        // that stays exactly zero (a normal force held at zero) or a second root within the same step would
        // otherwise make IDAS's continuation check fail ("root found at and very near t").
        reinit_ida(t);
      }
      result.events.push_back(std::move(ev));
      if (result.stats.events > options_.max_events)
        throw SolverError(fmt::format("more than {} events by t = {} s", options_.max_events, t));
    }
    result.append(tout, N_VGetArrayPointer(m.y));
    if (Ns > 0) {
      double t_s = tout;
      check(IDAGetSens(m.ida, &t_s, m.yS), "IDAGetSens");
      record_sens(tout);
    }
  }
  accumulate_stats_into(result);
  if (Ns > 0) {
    sens_result_.stats.residual_calls = m.sens.calls;
    sens_result_.stats.jacobian_evaluations = m.sens.evaluations;
  }
  return result;
}

}  // namespace edrive
