// The C functions IDAS calls back into the model (residual, Jacobian, sensitivity residual, roots, error
// messages) and the user data they share. A C++ exception cannot cross IDAS: a callback keeps it and returns
// -1 (unrecoverable), and the caller rethrows it after the IDAS call; a non-finite value returns 1, so that
// IDAS retries with a smaller step.
#pragma once

#include <exception>
#include <string>

#include <idas/idas.h>

#include "lib/model.h"
#include "solver/sensitivity_residual_cache.h"

namespace edrive {

struct IdaCallbackData {
  const Model* model = nullptr;
  Workspace* workspace = nullptr;            // the run's modes and scratch (IdaSession's)
  std::exception_ptr error;                  // thrown by a callback, not yet rethrown
  std::string ida_message;                   // IDAS's last error message, for the failure report
  SensitivityResidualCache* sens = nullptr;  // null: no sensitivities

  // Rethrows (once) what a callback caught during the last IDAS call.
  void rethrow_pending_error();
};

int ida_residual(realtype t, N_Vector y, N_Vector yp, N_Vector rr, void* user);
int ida_jacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* user, N_Vector,
                 N_Vector, N_Vector);
// resS_j = F_y s_j + F_y' s_j' + dF/dp_j for all j.
int ida_sensitivity_residual(int Ns, realtype t, N_Vector y, N_Vector yp, N_Vector r, N_Vector* yS, N_Vector* ypS,
                             N_Vector* resS, void* user, N_Vector, N_Vector, N_Vector);
int ida_zero_crossings(realtype t, N_Vector y, N_Vector yp, realtype* g, void* user);
void ida_error_handler(int code, const char* module, const char* function, char* msg, void* user);

}  // namespace edrive
