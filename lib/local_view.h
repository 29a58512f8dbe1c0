// What a component's residual sees: its local slots (own unknowns, port across values, signal inputs),
// their time derivatives, its parameters and modes. Templated on the scalar type (double or Dual).
#pragma once

#include "lib/ports.h"

namespace edrive {

// Handle of a component's own unknown.
struct VarRef {
  int slot = -1;
};
// Handle of a component's own equation (local residual row).
struct EqRef {
  int row = -1;
};
// Handle of a component's parameter (local index into its contiguous block of the model parameter vector).
struct ParamRef {
  int local = -1;
};
// Handle of a component's discrete mode.
struct ModeRef {
  int local = -1;
};

template <class S>
struct LocalView {
  double t = 0.0;
  const S* y = nullptr;
  const S* yp = nullptr;
  const S* p = nullptr;
  const int* modes = nullptr;

  const S& operator()(VarRef v) const { return y[v.slot]; }
  const S& der(VarRef v) const { return yp[v.slot]; }
  const S& operator()(const detail::PortHandle& port) const { return y[port.slot]; }
  const S& der(const detail::PortHandle& port) const { return yp[port.slot]; }
  const S& operator()(ParamRef p_ref) const { return p[p_ref.local]; }
  int mode(ModeRef m) const { return modes[m.local]; }
};

template <class S>
struct LocalResidual {
  S* r = nullptr;
  const S* y = nullptr;

  S& operator[](EqRef e) { return r[e.row]; }
  // Flow into the component at a physical port (added to the node balance).
  S& flow(const RotaryPort& port) { return r[port.row]; }
  S& flow(const ThermalPort& port) { return r[port.row]; }
  S& flow(const TranslationalPort& port) { return r[port.row]; }
  // The equation row a signal output owns (for outputs with their own dynamics).
  S& operator[](const SignalOutput& out) { return r[out.row]; }
  // Output equation: y_out - value = 0.
  void output(const SignalOutput& out, const S& value) { r[out.row] = y[out.slot] - value; }
};

}  // namespace edrive
