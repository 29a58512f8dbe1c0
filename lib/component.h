// The component contract. A component declares its unknowns, parameters, equations, ports and modes in
// its constructor, and writes its residual once as a template over the scalar type:
//
//   template <class S> void residual(const LocalView<S>& v, LocalResidual<S>& r) const;
//
// Element<Derived> instantiates it on double (for F) and on the dual number (for exact local Jacobian
// blocks dF/dy + cj dF/dy' and for dF/dp). See docs/architecture.md for a worked example.
#pragma once

#include <algorithm>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "lib/batch_evaluation.h"
#include "lib/dual.h"
#include "lib/local_view.h"
#include "lib/parameter_set.h"
#include "lib/ports.h"
#include "lib/warning_log.h"

namespace edrive {

class Model;
class System;

enum class VarKind { Differential, Algebraic };

struct VariableInfo {
  std::string name;  // local name; the model prefixes the component's full name
  std::string unit;
  VarKind kind = VarKind::Algebraic;
  double nominal = 1.0;  // scale for tolerances and structural probing
  double start = 0.0;    // initial value (fixed for differential unknowns, a guess for algebraic ones)
};

struct PortInfo {
  std::string name;
  PortKind kind = PortKind::Rotary;
  std::string unit;               // unit of the across value / signal
  int slot = -1;                  // local slot of the across value / signal
  int row = -1;                   // local row: flow contribution (physical) or output equation
  int global_id = -1;             // model-wide port id
  std::optional<double> start;    // start value this port proposes for its node's across unknown
  double nominal = 1.0;
  bool optional = false;          // thermal: if unconnected, heat goes to an implicit fixed temperature
  double default_across = 0.0;    // that temperature [K]
  int own_var = -1;               // signal output: index of the own variable it owns
};

enum class SlotKind { OwnVariable, PortAcross, SignalIn };
struct SlotInfo {
  SlotKind kind;
  int index;  // own variable index or port index
};

enum class RowKind { OwnEquation, PortFlow, SignalOut };
struct RowInfo {
  RowKind kind;
  int index;     // own equation index or port index
  std::string name;
};

struct ModeInfo {
  std::string name;
  int initial = 0;
  int min = 0;
  int max = 0;
};

// Where the model placed a component's slots, rows, parameters and modes.
struct ComponentLayout {
  std::vector<int> col_of_slot;  // global unknown index per local slot
  std::vector<double> factor_of_slot;  // slot value = factor * y[col] (kinematic clusters; 1 elsewhere)
  std::vector<int> row_of_local;  // global equation index per local row; -1 if eliminated (an implicit sink's port)
  int param_base = 0;
  int mode_base = 0;
  std::vector<int> jac_pos;  // CSC data index per (local row, local slot), row-major; -1 if outside the pattern
  std::vector<int> param_of_slot;  // parameter a slot reads instead of an unknown (col_of_slot -1), else -1
};

// Context a component is constructed in: its model and full hierarchical name.
struct ComponentContext {
  Model* model = nullptr;
  std::string full_name;
};

class Component {
 public:
  explicit Component(const ComponentContext& ctx);
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  // The component type in the engineer's words (e.g. "Inertia"); defined out of line per component.
  virtual std::string type_name() const = 0;

  const std::string& name() const { return name_; }
  Model& model() const { return *model_; }

  // Declarations, read by the model at assembly.
  const std::vector<VariableInfo>& variables() const { return vars_; }
  const std::vector<PortInfo>& ports() const { return ports_; }
  const std::vector<SlotInfo>& slots() const { return slots_; }
  const std::vector<RowInfo>& rows() const { return rows_; }
  const std::vector<std::string>& equations() const { return eq_names_; }
  const std::vector<ModeInfo>& modes() const { return modes_; }
  int num_slots() const { return static_cast<int>(slots_.size()); }
  int num_rows() const { return static_cast<int>(rows_.size()); }
  int num_parameters() const { return num_params_; }
  int param_base() const { return param_base_; }
  int num_zero_crossings() const { return num_zero_crossings_; }
  const PortInfo& port(int index) const { return ports_.at(static_cast<std::size_t>(index)); }
  PortInfo& port_mut(int index) { return ports_.at(static_cast<std::size_t>(index)); }
  // Looks up a port by local name; nullptr if none.
  const PortInfo* find_port(const std::string& local_name) const;

  // Evaluation on local arrays (slot values, parameter block, mode block).
  virtual void local_residual(double t, const double* y, const double* yp, const double* p, const int* modes,
                              double* r) const = 0;
  // The local residuals of `count` components of this one type (items[k].component all are), each gathered from
  // the flat layout: one virtual call per type and model evaluation (lib/batch_evaluation.h).
  virtual void batch_residual(const BatchArgs& args, const FlatSlots* items, int count) const = 0;
  // Dense local Jacobian d r / d slot with y seeded by cy and y' seeded by cyp: out[i * num_slots + s].
  virtual void local_jacobian(double t, const double* y, const double* yp, const double* p, const int* modes,
                              double cy, double cyp, double* out) const = 0;
  // d r / d p_j for the component's local parameter j.
  virtual void local_param_derivative(double t, const double* y, const double* yp, const double* p,
                                      const int* modes, int param_local, double* out) const = 0;

  // Zero-crossing functions (double only) and the mode update at a located crossing.
  // `direction[k]` is +1/-1 for a crossing found rising/falling, 0 otherwise. Returns true if a mode changed.
  virtual void zero_crossings(const LocalView<double>& /*v*/, double* /*g*/) const {}
  virtual bool update_modes(const LocalView<double>& /*v*/, const int* /*direction*/, int* /*modes*/) const {
    return false;
  }
  // Event iteration (Modelica's semantics): after an event has re-initialised the state, the solver asks every
  // component with modes whether its switching conditions still hold, without root information, and
  // re-initialises again until no mode changes. A component whose conditions can become true by a jump at
  // another component's event (a stuck clutch whose holding torque jumps above break-away) switches here.
  // `direction`: this component's roots located at this instant (+1/-1, 0 if not; all 0 when the pass has no
  // root, e.g. at the start): a condition whose crossing was located keeps the value the crossing gave it.
  // Returns true if a mode changed. The default keeps the modes (switches decided by their own roots only).
  virtual bool recheck_modes(const LocalView<double>& /*v*/, const int* /*direction*/, int* /*modes*/) const {
    return false;
  }

  // How this component stores kinetic energy, E = 1/2 inertia speed^2 (Drake's DoCalcKineticEnergy): the
  // parameter of its inertia [kg m2] or mass [kg] and the port whose across value is its speed. Energy balances
  // sum E, and meter the work done on it, over every component that has one, without a list of types.
  // nullopt (the default): the component stores none.
  struct KineticEnergyStorage {
    ParamRef inertia;
    detail::PortHandle speed;
  };
  virtual std::optional<KineticEnergyStorage> kinetic_energy_storage() const { return std::nullopt; }

  // Declares a parameter in the model-level vector (checked against its range). Call it only from the
  // constructor of the component (or from property helpers such as declare_lubricant() it calls there).
  ParamRef parameter(const std::string& name, const std::string& unit, double value, Range range,
                     const std::string& description = "");
  // Declares the beta of a diagnosis effect, "effect.<id>" (nominal 0), from its declaration (lib/effect.h:
  // EDRIVE_DECLARE_EFFECT in the .cpp of the component that owns it). Throws ModelError for an undeclared id.
  ParamRef effect(const std::string& id);
  // The current value of one of this component's parameters, for code outside the residual (accessors,
  // post-processing); the residual reads parameters through its LocalView, where they carry dual derivatives.
  double value(ParamRef p) const;

  // The warning log that listens to the model while it evaluates the components at an occasion's state (a
  // workspace's, lib/warning_listener.h), else nullptr. For property helpers a component embeds
  // (declare_lubricant()), which report as that component.
  WarningLog* listening_warning_log() const;

  // Called by the model at assembly.
  ComponentLayout& layout() { return layout_; }
  const ComponentLayout& layout() const { return layout_; }

 protected:
  VarRef variable(const std::string& name, const std::string& unit, VarKind kind, double nominal = 1.0,
                  double start = 0.0);
  EqRef equation(const std::string& name);
  ModeRef mode(const std::string& name, int initial, int min, int max);
  void declare_zero_crossings(int n) { num_zero_crossings_ = n; }

  // Reports a warning for the user (e.g. a correlation used outside its validity range) into the warning log
  // that listens (listening_warning_log()); call it from the double evaluation of the residual whenever the
  // condition holds: the log counts the occasions (operating points, output times) it holds at and shows each
  // distinct warning once.
  // `message` is fixed text (it identifies the warning); `detail` formats the values at this evaluation,
  // only while the log listens (so the check costs nothing at the solver's trial states).
  void warn(std::string_view message) const {
    if (WarningLog* log = listening_warning_log()) log->report(name_, message);
  }
  template <class... A>
  void warn(std::string_view message, fmt::format_string<A...> detail, A&&... args) const {
    if (WarningLog* log = listening_warning_log()) log->report(name_, message, fmt::format(detail, std::forward<A>(args)...));
  }

  RotaryPort rotary_port(const std::string& name, std::optional<double> start_w = std::nullopt);
  // A heat port. Optional ports left unconnected dissipate into an implicit fixed temperature.
  ThermalPort thermal_port(const std::string& name, std::optional<double> start_T = std::nullopt);
  ThermalPort optional_heat_port(const std::string& name, double default_T_K = 293.15);
  // A translational flange: velocity v [m/s] across, force [N] through.
  TranslationalPort translational_port(const std::string& name, std::optional<double> start_v = std::nullopt);
  SignalInput signal_input(const std::string& name, const std::string& unit, double nominal = 1.0);
  // A signal output owns an unknown and one equation row. Algebraic outputs write r.output(out, value);
  // a differential output (a filter state) writes its own equation into r[out].
  SignalOutput signal_output(const std::string& name, const std::string& unit, double nominal = 1.0,
                             double start = 0.0, VarKind kind = VarKind::Algebraic);
  LoadInput load_input(const std::string& name);
  LoadOutput load_output(const std::string& name);
  // Two physical ports of one component that are the same node (a rigid body's two flanges).
  void rigid(const RotaryPort& a, const RotaryPort& b);
  // A fixed kinematic ratio w_a = ratio * w_b (ideal gear, gear mesh): the model merges the two shafts into
  // one kinematic cluster with one speed unknown, so rigid couplings never raise the DAE index.
  void kinematic_ratio(const RotaryPort& a, const RotaryPort& b, double ratio);
  // Rolling without slip, v = ratio * w (a rigid wheel of radius `ratio` [m]): one cluster unknown as above.
  void kinematic_ratio(const TranslationalPort& a, const RotaryPort& b, double ratio);

 private:
  template <class P>
  P physical_port(const std::string& name, PortKind kind, const std::string& unit, double nominal,
                  std::optional<double> start, bool optional, double default_across);

  Model* model_;
  std::string name_;
  std::vector<VariableInfo> vars_;
  std::vector<PortInfo> ports_;
  std::vector<SlotInfo> slots_;
  std::vector<RowInfo> rows_;
  std::vector<std::string> eq_names_;
  std::vector<ModeInfo> modes_;
  int param_base_ = -1;
  int num_params_ = 0;
  int num_zero_crossings_ = 0;
  ComponentLayout layout_;
};

namespace detail {
// Buffer of dual numbers for one evaluation, on the stack up to kStackSize (the heap above): the evaluation keeps
// no state in the component, so a const component is read-only during a run.
template <class D>
class DualBuffer {
 public:
  explicit DualBuffer(int n) : data_(n <= kStackSize ? reinterpret_cast<D*>(stack_) : heap_data(n)) {}
  D& operator[](int i) { return data_[i]; }
  D* data() { return data_; }

 private:
  static constexpr int kStackSize = 48;
  D* heap_data(int n) {
    heap_.resize(static_cast<std::size_t>(n));
    return heap_.data();
  }
  alignas(D) unsigned char stack_[kStackSize * sizeof(D)];
  std::vector<D> heap_;
  D* data_;
};
}  // namespace detail

// CRTP base that turns the templated residual into the virtual evaluation interface.
template <class Derived>
class Element : public Component {
 public:
  using Component::Component;

  void local_residual(double t, const double* y, const double* yp, const double* p, const int* modes,
                      double* r) const override {
    for (int i = 0; i < num_rows(); ++i) r[i] = 0.0;
    LocalView<double> v{t, y, yp, p, modes};
    LocalResidual<double> res{r, y};
    static_cast<const Derived*>(this)->residual(v, res);
  }

  void batch_residual(const BatchArgs& args, const FlatSlots* items, int count) const override {
    for (int k = 0; k < count; ++k) {
      const FlatSlots& e = items[k];
      double* ly = args.buf;
      double* lyp = args.buf + e.num_slots;
      args.gather(e, ly, lyp);
      double* r = args.local_r + e.row_begin;
      for (int i = 0; i < e.num_rows; ++i) r[i] = 0.0;
      LocalView<double> v{args.t, ly, lyp, args.params + e.param_base, args.modes + e.mode_base};
      LocalResidual<double> res{r, ly};
      static_cast<const Derived*>(e.component)->residual(v, res);
    }
  }

  // Right-sized duals: one pass of SmallDual covers a component of up to 4 slots, larger ones take passes of
  // LargeDual (8 slots each).
  void local_jacobian(double t, const double* y, const double* yp, const double* p, const int* modes, double cy,
                      double cyp, double* out) const override {
    if (num_slots() <= static_cast<int>(kSmallDualDirections))
      jacobian_passes<SmallDual>(t, y, yp, p, modes, cy, cyp, out);
    else
      jacobian_passes<LargeDual>(t, y, yp, p, modes, cy, cyp, out);
  }

  void local_param_derivative(double t, const double* y, const double* yp, const double* p, const int* modes,
                              int param_local, double* out) const override {
    const int ns = num_slots();
    const int nr = num_rows();
    const int np = num_parameters();
    detail::DualBuffer<SmallDual> ad_y(ns), ad_yp(ns), ad_p(np), ad_r(nr);
    for (int s = 0; s < ns; ++s) {
      new (&ad_y[s]) SmallDual(y[s]);
      new (&ad_yp[s]) SmallDual(yp[s]);
    }
    for (int j = 0; j < np; ++j) new (&ad_p[j]) SmallDual(p[j]);
    for (int i = 0; i < nr; ++i) new (&ad_r[i]) SmallDual();
    ad_p[param_local].d[0] = 1.0;
    LocalView<SmallDual> v{t, ad_y.data(), ad_yp.data(), ad_p.data(), modes};
    LocalResidual<SmallDual> res{ad_r.data(), ad_y.data()};
    static_cast<const Derived*>(this)->residual(v, res);
    for (int i = 0; i < nr; ++i) out[i] = ad_r[i].d[0];
  }

 private:
  // Dense local Jacobian in passes of D::directions slots: seed y by cy and y' by cyp, evaluate, read off.
  template <class D>
  void jacobian_passes(double t, const double* y, const double* yp, const double* p, const int* modes, double cy,
                       double cyp, double* out) const {
    constexpr int kN = static_cast<int>(D::directions);
    const int ns = num_slots();
    const int nr = num_rows();
    const int np = num_parameters();
    detail::DualBuffer<D> ad_y(ns), ad_yp(ns), ad_p(np), ad_r(nr);
    for (int s = 0; s < ns; ++s) {
      new (&ad_y[s]) D(y[s]);
      new (&ad_yp[s]) D(yp[s]);
    }
    for (int j = 0; j < np; ++j) new (&ad_p[j]) D(p[j]);
    for (int c = 0; c < ns; c += kN) {
      const int m = std::min(kN, ns - c);
      for (int k = 0; k < m; ++k) {
        ad_y[c + k].d[k] = cy;
        ad_yp[c + k].d[k] = cyp;
      }
      for (int i = 0; i < nr; ++i) new (&ad_r[i]) D();
      LocalView<D> v{t, ad_y.data(), ad_yp.data(), ad_p.data(), modes};
      LocalResidual<D> res{ad_r.data(), ad_y.data()};
      static_cast<const Derived*>(this)->residual(v, res);
      for (int i = 0; i < nr; ++i)
        for (int k = 0; k < m; ++k) out[i * ns + c + k] = ad_r[i].d[k];
      for (int k = 0; k < m; ++k) {
        ad_y[c + k].d[k] = 0.0;
        ad_yp[c + k].d[k] = 0.0;
      }
    }
  }
};

}  // namespace edrive
