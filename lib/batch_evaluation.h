// Batched residual evaluation: the model groups its components by type and calls each group's
// Component::batch_residual once (lib/model.cpp), so a type's templated residual runs inlined in one loop instead
// of behind one virtual call per component (docs/performance.md, "Where the time goes").
#pragma once

namespace edrive {

class Component;

// A slot that reads a parameter instead of an unknown (an eliminated implicit sink's temperature).
struct FixedSlot {
  int slot, param;
};

// One component's place in the assembled system's flat arrays.
struct FlatSlots {
  const Component* component;
  int slot_begin, num_slots, row_begin, num_rows, param_base, mode_base;
  int fixed_begin, fixed_count;  // its parameter slots in the FixedSlot array
};

// What a batch of residuals reads (the state, the flat layout, parameters, modes) and writes (local rows).
struct BatchArgs {
  double t;
  const double* y;
  const double* yp;
  const int* cols;         // unknown per flat slot
  const double* factors;   // slot value = factor * y[col] (kinematic clusters); 0 for a parameter slot
  const FixedSlot* fixed;  // parameter slots
  const double* params;
  const int* modes;
  double* local_r;         // local residual rows of all components, FlatSlots::row_begin on
  double* buf;             // room for the slots and their derivatives of the largest component

  // The slot values of one component into ly and lyp.
  void gather(const FlatSlots& e, double* ly, double* lyp) const {
    const int* col = cols + e.slot_begin;
    const double* f = factors + e.slot_begin;
    for (int s = 0; s < e.num_slots; ++s) {
      ly[s] = f[s] * y[col[s]];
      lyp[s] = f[s] * yp[col[s]];
    }
    for (int k = e.fixed_begin; k < e.fixed_begin + e.fixed_count; ++k) {
      ly[fixed[k].slot] = fixed[k].param >= 0 ? params[fixed[k].param] : 0.0;
      lyp[fixed[k].slot] = 0.0;
    }
  }
};

}  // namespace edrive
