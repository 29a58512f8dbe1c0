// What a failed IDAS call tells the user: the flag by name, and for a failed step or initialisation the time
// and the equations and unknowns that stand out, by their model names.
#pragma once

#include <string>

#include <sundials/sundials_nvector.h>

#include "lib/model.h"
#include "solver/ida_callbacks.h"

namespace edrive {

// IDAS's name of a return flag ("IDA_CONV_FAIL").
std::string ida_flag_name(int flag);
// Throws SolverError naming the SUNDIALS call `what` if `flag` is an error.
void check_sundials(int flag, const char* what);
// A failed IDASolve: time, the equation with the largest weighted residual, the variables with the largest
// weighted local error.
std::string describe_step_failure(const Model& model, void* ida, const IdaCallbackData& cb, int flag, double t_requested);
// A failed IDACalcIC at t for `why` (the start, an event, a restart): the equation with the largest residual
// at the start values y, y'.
std::string describe_ic_failure(const Model& model, const IdaCallbackData& cb, int flag, const char* why, double t,
                                N_Vector y, N_Vector yp);

}  // namespace edrive
