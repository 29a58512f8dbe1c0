// Owners of the SUNDIALS objects one transient run creates: each frees its object when it goes out of scope,
// so a run that throws half-way leaks nothing. Internal to solver/ (every SUNDIALS call lives there).
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace edrive {

struct SundialsContextFree {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct NVectorDestroy {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct SunMatrixDestroy {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SunLinearSolverFree {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct IdaMemoryFree {
  void operator()(void* mem) const { IDAFree(&mem); }
};

using SundialsContext = std::unique_ptr<std::remove_pointer_t<SUNContext>, SundialsContextFree>;
using OwnedVector = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDestroy>;
using OwnedMatrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, SunMatrixDestroy>;
using OwnedLinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SunLinearSolverFree>;
// IDAS's solver memory (IDACreate).
using IdaMemory = std::unique_ptr<void, IdaMemoryFree>;

// Ns vectors cloned from one template (the sensitivities s_j or s_j'), as IDAS takes them: N_Vector*.
class OwnedVectorArray {
 public:
  OwnedVectorArray() = default;
  OwnedVectorArray(int count, N_Vector like) : count_(count), vectors_(N_VCloneVectorArray(count, like)) {}
  ~OwnedVectorArray() {
    if (vectors_ != nullptr) N_VDestroyVectorArray(vectors_, count_);
  }
  OwnedVectorArray(const OwnedVectorArray&) = delete;
  OwnedVectorArray& operator=(const OwnedVectorArray&) = delete;
  OwnedVectorArray(OwnedVectorArray&& other) noexcept : count_(other.count_), vectors_(other.vectors_) { other.vectors_ = nullptr; }
  OwnedVectorArray& operator=(OwnedVectorArray&& other) noexcept {
    std::swap(count_, other.count_);
    std::swap(vectors_, other.vectors_);
    return *this;
  }

  N_Vector* get() const { return vectors_; }
  N_Vector operator[](int j) const { return vectors_[j]; }
  int size() const { return count_; }

 private:
  int count_ = 0;
  N_Vector* vectors_ = nullptr;
};

}  // namespace edrive
