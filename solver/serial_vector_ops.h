// Optimised loops for the serial N_Vector operations IDAS calls in every step.
//
// Why: the Debian build of SUNDIALS 6.4 (libsundials-idas5 6.4.1+dfsg1-3) compiles its serial vector kernels
// without optimisation: N_VWSqrSumLocal_Serial keeps its running sum on the stack (a store and a load per
// element), and a 124-element N_VLinearSum costs ~2 500 instructions (callgrind, WLTC vehicle run). Those
// kernels took about half of the cycle run's solver time (docs/performance.md "Vector kernels").
//
// What: use_optimised_serial_ops(v) replaces, in v's operation table, the element-wise operations, the
// norms and the fused/array operations with loops compiled with this project's flags. The vector stays a
// SUNDIALS serial vector (same content, same N_VGetArrayPointer); clones copy the table, so installing it on
// the vector IDAS is initialised with covers every work vector. Each operation computes what the SUNDIALS
// documentation specifies (user guide, "Description of the NVECTOR operations") in the same order of
// summation as the library's serial kernels, so results agree to the last bit where no fused multiply-add is
// generated (tests/solver/test_serial_vector_ops.cpp checks each one against the library's own kernel).
// Operations used only with constraints or MPI keep the library's kernels.
#pragma once

#include <sundials/sundials_nvector.h>

namespace edrive {

// `v` must be a serial vector (N_VGetVectorID(v) == SUNDIALS_NVEC_SERIAL); throws SolverError otherwise.
void use_optimised_serial_ops(N_Vector v);

}  // namespace edrive
