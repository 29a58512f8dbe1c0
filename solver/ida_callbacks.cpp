#include "solver/ida_callbacks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace edrive {

void IdaCallbackData::rethrow_pending_error() {
  if (error) {
    auto e = error;
    error = nullptr;
    std::rethrow_exception(e);
  }
}

int ida_residual(realtype t, N_Vector y, N_Vector yp, N_Vector rr, void* user) {
  auto* cb = static_cast<IdaCallbackData*>(user);
  try {
    const int n = cb->model->size();
    double* r = N_VGetArrayPointer(rr);
    cb->model->residual(*cb->workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), r);
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(r[i])) return 1;  // recoverable: IDA retries with a smaller step
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int ida_jacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector /*r*/, SUNMatrix J, void* user, N_Vector,
                 N_Vector, N_Vector) {
  auto* cb = static_cast<IdaCallbackData*>(user);
  try {
    const SparsePattern& p = cb->model->jacobian_pattern();
    std::copy(p.col_ptr.begin(), p.col_ptr.end(), SUNSparseMatrix_IndexPointers(J));
    std::copy(p.row_ind.begin(), p.row_ind.end(), SUNSparseMatrix_IndexValues(J));
    double* data = SUNSparseMatrix_Data(J);
    cb->model->jacobian(*cb->workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj, data);
    for (std::int64_t k = 0; k < p.nnz(); ++k)
      if (!std::isfinite(data[k])) return 1;
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int ida_sensitivity_residual(int Ns, realtype t, N_Vector y, N_Vector yp, N_Vector /*r*/, N_Vector* yS, N_Vector* ypS,
                             N_Vector* resS, void* user, N_Vector, N_Vector, N_Vector) {
  auto* cb = static_cast<IdaCallbackData*>(user);
  try {
    SensitivityResidualCache& cache = *cb->sens;
    ++cache.calls;
    cache.update(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));
    for (int j = 0; j < Ns; ++j)
      if (!cache.residual(j, N_VGetArrayPointer(yS[j]), N_VGetArrayPointer(ypS[j]), N_VGetArrayPointer(resS[j])))
        return 1;  // recoverable
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int ida_zero_crossings(realtype t, N_Vector y, N_Vector yp, realtype* g, void* user) {
  auto* cb = static_cast<IdaCallbackData*>(user);
  try {
    cb->model->zero_crossings(*cb->workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

void ida_error_handler(int /*code*/, const char* module, const char* function, char* msg, void* user) {
  auto* cb = static_cast<IdaCallbackData*>(user);
  cb->ida_message = fmt::format("{}/{}: {}", module, function, msg);
}

}  // namespace edrive
