#include "solver/ida_failure_report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <vector>

#include <fmt/format.h>
#include <idas/idas.h>
#include <nvector/nvector_serial.h>

#include "lib/error.h"
#include "solver/sundials_handles.h"

namespace edrive {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// "; largest weighted residual: equation ..." at IDAS's current state, each residual weighted by the error
// weight of its matched unknown.
std::string largest_weighted_residual(const Model& model, Workspace& ws, double t, N_Vector y, N_Vector yp, N_Vector ewt) {
  const int n = model.size();
  std::vector<double> F(at(n));
  try {
    model.residual(ws, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), F.data());
    const double* w = N_VGetArrayPointer(ewt);
    int worst = 0;
    double worst_val = -1.0;
    const auto& match = model.matching();
    for (int i = 0; i < n; ++i) {
      const int col = match.empty() || match[at(i)] < 0 ? i : match[at(i)];
      const double v = std::isfinite(F[at(i)]) ? std::abs(F[at(i)]) * w[col] : INFINITY;
      if (v > worst_val) {
        worst_val = v;
        worst = i;
      }
    }
    return fmt::format("; largest weighted residual: equation '{}' (F = {:.3g})", model.equations()[at(worst)].name, F[at(worst)]);
  } catch (const std::exception& e) {
    return std::string("; residual evaluation failed: ") + e.what();
  }
}

// "; largest error weights: ..." the three unknowns with the largest weighted local error estimate.
std::string largest_local_errors(const Model& model, N_Vector y, N_Vector ewt, N_Vector ele) {
  const int n = model.size();
  const double* w = N_VGetArrayPointer(ewt);
  const double* e = N_VGetArrayPointer(ele);
  std::vector<int> idx(at(n));
  for (int i = 0; i < n; ++i) idx[at(i)] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::abs(e[a] * w[a]) > std::abs(e[b] * w[b]); });
  std::string msg = "; largest error weights:";
  for (int k = 0; k < std::min(n, 3); ++k) {
    const int i = idx[at(k)];
    msg += fmt::format(" {} ({:.3g}, value {:.6g})", model.unknowns()[at(i)].name, std::abs(e[i] * w[i]), N_VGetArrayPointer(y)[i]);
  }
  return msg;
}

}  // namespace

// IDAGetReturnFlagName allocates its result.
std::string ida_flag_name(int flag) {
  char* c = IDAGetReturnFlagName(flag);
  std::string out = c ? c : fmt::format("flag {}", flag);
  std::free(c);
  return out;
}

void check_sundials(int flag, const char* what) {
  if (flag < 0) throw SolverError(fmt::format("SUNDIALS call {} failed: {} (flag {})", what, ida_flag_name(flag), flag));
}

std::string describe_step_failure(const Model& model, void* ida, const IdaCallbackData& cb, int flag, double t_requested) {
  double t_cur = t_requested;
  IDAGetCurrentTime(ida, &t_cur);
  N_Vector ycur = nullptr, ypcur = nullptr;
  IDAGetCurrentY(ida, &ycur);
  IDAGetCurrentYp(ida, &ypcur);
  std::string msg = fmt::format("IDA failed at t = {:.9g} s: {}", t_cur, ida_flag_name(flag));
  if (!cb.ida_message.empty()) msg += " (" + cb.ida_message + ")";
  if (ycur == nullptr || ypcur == nullptr || model.size() == 0) return msg;
  const OwnedVector ewt(N_VClone(ycur)), ele(N_VClone(ycur));
  IDAGetErrWeights(ida, ewt.get());
  const bool have_ele = IDAGetEstLocalErrors(ida, ele.get()) >= 0;
  msg += largest_weighted_residual(model, *cb.workspace, t_cur, ycur, ypcur, ewt.get());
  if (have_ele) msg += largest_local_errors(model, ycur, ewt.get(), ele.get());
  return msg;
}

std::string describe_ic_failure(const Model& model, const IdaCallbackData& cb, int flag, const char* why, double t,
                                N_Vector y, N_Vector yp) {
  const int n = model.size();
  std::string msg = fmt::format("consistent initialisation (IDACalcIC, {}) failed at t = {} s: {}", why, t, ida_flag_name(flag));
  if (!cb.ida_message.empty()) msg += " (" + cb.ida_message + ")";
  std::vector<double> F(at(n));
  model.residual(*cb.workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), F.data());
  int worst = 0;
  for (int i = 1; i < n; ++i)
    if (!(std::abs(F[at(i)]) <= std::abs(F[at(worst)]))) worst = i;
  if (n > 0)
    msg += fmt::format("; largest residual at the start values: equation '{}' (F = {:.3g})", model.equations()[at(worst)].name, F[at(worst)]);
  return msg;
}

}  // namespace edrive
