// The model: owns all components and the parameter vector; assembles connection sets into one residual
// F(t, y, y') = 0 with a fixed sparse Jacobian pattern; runs the structural check. Once assembled it is
// read-only during a run: the per-run state (modes, scratch, warnings) is a Workspace passed to every evaluation.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "lib/component.h"
#include "lib/parameter_set.h"
#include "lib/result.h"
#include "lib/sparse_pattern.h"
#include "lib/system.h"
#include "lib/workspace.h"

namespace edrive {

// One unknown of the assembled model.
struct UnknownInfo {
  std::string name;  // full name, e.g. "bench.J1.flange_a.w" or "bench.spring.phi_rel"
  std::string unit;
  double nominal = 1.0;
  double start = 0.0;
  bool differential = false;  // derived from the residual's dependence on y'
};

// One equation of the assembled model.
struct EquationInfo {
  std::string name;  // e.g. "bench.spring.phi_rel equation" or "torque balance at bench.J1.flange_a"
};

class Model : public System {
 public:
  explicit Model(std::string name = "");
  ~Model() override;

  const std::string& name() const { return prefix_; }
  ParameterSet& parameters() { return params_; }
  const ParameterSet& parameters() const { return params_; }

  // Builds connection sets, global indices, the Jacobian pattern; then runs the structural check.
  // Throws ModelError naming unconnected inputs, unknown ports, unmatched variables/equations.
  void assemble();
  // For component-level probing only (the generic Jacobian test): assembles without the structural check.
  void assemble_unchecked();
  bool assembled() const { return assembled_; }

  int size() const { return static_cast<int>(unknowns_.size()); }
  const std::vector<UnknownInfo>& unknowns() const { return unknowns_; }
  const std::vector<EquationInfo>& equations() const { return equations_; }
  int index_of(const std::string& unknown_name) const;  // throws ModelError
  // Any port's across value as (unknown index, factor): value = factor * y[index]. Name "<component>.<port>.w"
  // (or ".T"); ports in one kinematic cluster share the unknown with their speed ratio as factor.
  std::pair<int, double> across(const std::string& port_across_name) const;
  const SparsePattern& jacobian_pattern() const { return pattern_; }
  // Structural pattern (entries that are non-zero at probed states), CSC, for matching.
  const SparsePattern& structural_pattern() const { return structural_; }
  // Row -> matched column of the maximum matching (valid after a successful assemble()).
  const std::vector<int>& matching() const { return row_match_; }

  // Initial values: differential starts are fixed, algebraic ones are guesses.
  std::vector<double> start_values() const;
  std::vector<double> differential_ids() const;  // 1.0 differential, 0.0 algebraic (for IDASetId)

  // Variables the assembly eliminated from the DAE, kept under their names for results: the heat flow
  // `<component>.<port>_sink.Q_flow` and temperature `<component>.<port>_sink.port.T` of every unconnected
  // optional heat port (Modelica's useHeatPort = false). The port then reads its sink temperature, the parameter
  // `<component>.<port>_sink.T`, as a constant, and its heat flow leaves the system (docs/architecture.md).
  const std::vector<UnknownInfo>& eliminated() const { return eliminated_; }
  // Their values at a state in the workspace's modes, in the order of eliminated(). y' may be nullptr (zeros:
  // a steady state).
  void eliminated_values(Workspace& ws, double t, const double* y, const double* yp, double* out) const;
  // An unknown's or an eliminated variable's value at a state by name, in the initial modes (a fresh workspace:
  // for steady states; a run's eliminated variables are columns of its Result); throws ModelError if neither.
  double value_of(const std::string& name, const double* y, const double* yp = nullptr, double t = 0.0) const;

  // The per-run state of an evaluation (lib/workspace.h): every mode at its declared initial value, the scratch
  // buffers, an empty warning log. The one place the modes are set to their initial values: a solver makes one
  // per run. Throws ModelError if the model is not assembled.
  Workspace make_workspace() const;

  // Evaluation. Each takes the workspace of the run (made by this model: ModelError otherwise): it reads the
  // modes there and uses its scratch, so the model itself does not change.
  // F(t, y, y'). `F` has size(); each component's contributions are added to its rows.
  void residual(Workspace& ws, double t, const double* y, const double* yp, double* F) const;
  // J = dF/dy + cj dF/dy' into the data array of jacobian_pattern() (fixed for the run).
  void jacobian(Workspace& ws, double t, const double* y, const double* yp, double cj, double* data) const;
  // dF/dp for one parameter (global index), from the same dual evaluation.
  void residual_param_derivative(Workspace& ws, double t, const double* y, const double* yp, int param, double* out) const;

  // The flow a component contributes into one of its physical ports at a state (e.g. the heat a loss
  // component gives off: -flow_into(heat_port)). Evaluates only that component. y' may be nullptr (zeros).
  double flow_into(Workspace& ws, const detail::PortHandle& port, double t, const double* y, const double* yp) const;
  // A component's own unknown or a signal output by local slot, at a state.
  double local_value(const detail::PortHandle& port, const double* y) const;

  // Modes and events: the modes are the workspace's (Workspace::modes()).
  int num_zero_crossings() const { return num_roots_; }
  void zero_crossings(Workspace& ws, double t, const double* y, const double* yp, double* g) const;
  // Updates the workspace's modes after located crossings (direction per root: +1, -1, 0). Returns the
  // components whose mode changed.
  std::vector<const Component*> update_modes(Workspace& ws, double t, const double* y, const double* yp,
                                             const int* direction) const;
  // Event iteration: Component::recheck_modes of every component with modes at a (re-initialised) state.
  // `direction`: the roots located at this instant (as for update_modes), or nullptr for none.
  // Returns the components whose mode changed.
  std::vector<const Component*> recheck_modes(Workspace& ws, double t, const double* y, const double* yp,
                                              const int* direction) const;
  // The workspace's modes that differ from `before` (a copy of its modes() taken earlier), with their
  // component and name.
  std::vector<ModeChange> mode_changes_since(const Workspace& ws, const std::vector<int>& before) const;
  // Name of root function k: "<component> zero crossing i".
  std::string zero_crossing_name(int k) const;

  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  // Evaluates every component at the state (t, y, y') with the workspace's log listening (lib/warning_listener.h)
  // and counts what they report as one occasion at `where` (e.g. "t = 12.5 s") in that log. y' may be nullptr
  // (zeros: a steady state; the validity checks read states, not derivatives).
  // `where` is called only if something was reported (a run counts thousands of output times).
  void count_warning_occasion(Workspace& ws, Occasion kind, const std::function<std::string()>& where, double t,
                              const double* y, const double* yp = nullptr) const;
  const Component* find_component(const std::string& full_name) const;

  // Resolves a port by full name (component.port or alias); throws ModelError if unknown.
  detail::PortHandle resolve_port(const std::string& full_name) const;

 private:
  // Construction internals, used by System (add, connect) and Component (ports, rigid and kinematic couplings).
  friend class System;
  friend class Subsystem;
  friend class Component;
  Component& adopt(std::unique_ptr<Component> c);
  Subsystem& adopt_subsystem(std::unique_ptr<Subsystem> s);
  int register_port(Component* owner, int local_index);
  void union_ports(int a, int b);
  // w_a = ratio * w_b between two rotary ports (merged into one speed unknown at assembly).
  void couple_kinematically(int a, int b, double ratio, const std::string& by);
  void connect_signal(const SignalOutput& out, const SignalInput& in);
  void add_alias(const std::string& full_alias, const detail::PortHandle& port);
  void require_not_assembled(const std::string& what) const;
  bool resolve_port_noexcept_check(const std::string& full) const;

  void assemble_impl(bool check_structure);
  void eliminate_implicit_heat_sinks();
  void build_nodes_and_indices();
  void build_patterns();
  struct LocalStructure;
  LocalStructure probe_local_structure(const Component& c, std::mt19937_64& rng, std::mt19937_64& rng_pattern) const;
  void check_declared_kinds(const Component& c, const std::vector<char>& derivative) const;
  double slot_start(const Component& c, int slot) const;    // start value of the unknown (or parameter) a slot reads
  double slot_nominal(const Component& c, int slot) const;  // its nominal; 0 for a parameter slot
  double flow_at(Workspace& ws, const Component& c, int port, double t, const double* y, const double* yp) const;
  void check_structure();
  void check_owner(const Workspace& ws) const;
  void gather(const Component& c, const double* y, const double* yp, double* ly, double* lyp) const;
  void build_flat_layout();
  void group_by_type();

  // Every component's layout copied into contiguous arrays at assembly, in component order, for the
  // residual/Jacobian loops: they then read one stream instead of three heap vectors per component
  // (docs/performance.md "Where the time goes").
  struct FlatComponent {
    FlatSlots slots;
    int jac_begin, jac_count;
  };
  // One local Jacobian entry that is in the pattern: local index i * num_slots + s, CSC position, slot factor.
  struct JacobianEntry {
    int local, pos;
    double factor;
  };
  BatchArgs batch_args(Workspace& ws, double t, const double* y, const double* yp) const;
  std::vector<FlatComponent> flat_;
  // The components grouped by type, each group [begin, begin + count) of batch_items_ (Model::residual).
  std::vector<FlatSlots> batch_items_;
  std::vector<std::pair<int, int>> batch_groups_;
  std::vector<int> flat_cols_, flat_rows_;
  std::vector<JacobianEntry> flat_jac_;
  std::vector<FixedSlot> flat_fixed_;
  std::vector<double> flat_factors_;
  // The residual's assembly transposed: for equation row i, the local rows (indices into the workspace's local
  // rows, one per entry of flat_rows_) that add to it, in component order. The components first write all their
  // local residuals, then each row sums its sources in a register: scattering F[row] += r component by component
  // made every node-balance row a chain of dependent loads and stores (half of Model::residual's time on the
  // chain benchmark).
  std::vector<int> row_source_ptr_, row_source_;

  ParameterSet params_;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<std::unique_ptr<Subsystem>> subsystems_;
  std::unordered_map<std::string, Component*> by_name_;
  std::unordered_map<std::string, detail::PortHandle> aliases_;
  // Port registry: global port id -> (component, local port index); union-find parent.
  std::vector<std::pair<Component*, int>> port_table_;
  std::vector<int> uf_parent_;
  // Kinematic clusters: weighted union-find over ports, w_port = factor * w_parent.
  std::vector<int> kin_parent_;
  std::vector<double> kin_factor_;
  std::pair<int, double> kin_find(int x);
  std::map<int, int> signal_source_;  // global id of a signal input -> global id of the output
  std::vector<int> initial_modes_;  // every component's declared initial modes (make_workspace)
  int num_roots_ = 0;
  std::vector<int> root_base_;  // first root index per component
  std::vector<std::size_t> with_roots_;  // components that have zero crossings

  bool assembled_ = false;
  std::vector<UnknownInfo> unknowns_;
  std::vector<EquationInfo> equations_;
  std::unordered_map<std::string, int> unknown_by_name_;
  std::unordered_map<std::string, std::pair<int, double>> across_alias_;
  // The implicit sink of an unconnected optional heat port: the component's port reads parameter `param`.
  struct ImplicitSink {
    const Component* owner;
    int port, param;
  };
  std::vector<ImplicitSink> sinks_;
  std::vector<int> sink_of_port_;  // global port id -> index into sinks_, or -1
  std::vector<UnknownInfo> eliminated_;
  SparsePattern pattern_;
  SparsePattern structural_;
  std::vector<int> row_match_;
  std::size_t scratch_size_ = 0;  // the largest component's gathered slots and local block (Workspace scratch)
};

template <class T, class... Args>
T& System::add(const std::string& name, Args&&... args) {
  model_->require_not_assembled("add component '" + full_name(name) + "'");
  auto c = std::make_unique<T>(ComponentContext{model_, full_name(name)}, std::forward<Args>(args)...);
  T& ref = *c;
  model_->adopt(std::move(c));
  return ref;
}

template <class T, class... Args>
T& System::add_subsystem(const std::string& name, Args&&... args) {
  auto s = std::make_unique<T>(*this, name, std::forward<Args>(args)...);
  T& ref = *s;
  model_->adopt_subsystem(std::move(s));
  return ref;
}

}  // namespace edrive
