#include "lib/model.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <random>
#include <set>
#include <typeindex>
#include <typeinfo>

#include <btf.h>
#include <fmt/format.h>

#include "lib/error.h"
#include "lib/warning_listener.h"

namespace edrive {

namespace {
const char* across_symbol(PortKind k) {
  return k == PortKind::Thermal ? "T" : k == PortKind::Translational ? "v" : "w";
}
const char* balance_name(PortKind k) {
  return k == PortKind::Thermal ? "heat-flow balance" : k == PortKind::Translational ? "force balance" : "torque balance";
}
}  // namespace

Model::Model(std::string name) : System(this, std::move(name)) {}
Model::~Model() = default;

void Model::require_not_assembled(const std::string& what) const {
  if (assembled_) throw ModelError(fmt::format("model '{}' is already assembled: cannot {}", prefix_, what));
}

Component& Model::adopt(std::unique_ptr<Component> c) {
  if (by_name_.count(c->name()) != 0) throw ModelError(fmt::format("component name '{}' is used twice", c->name()));
  by_name_.emplace(c->name(), c.get());
  components_.push_back(std::move(c));
  return *components_.back();
}

Subsystem& Model::adopt_subsystem(std::unique_ptr<Subsystem> s) {
  subsystems_.push_back(std::move(s));
  return *subsystems_.back();
}

int Model::register_port(Component* owner, int local_index) {
  port_table_.emplace_back(owner, local_index);
  uf_parent_.push_back(static_cast<int>(uf_parent_.size()));
  kin_parent_.push_back(static_cast<int>(kin_parent_.size()));
  kin_factor_.push_back(1.0);
  return static_cast<int>(port_table_.size()) - 1;
}

namespace {
int uf_find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}
}  // namespace

void Model::union_ports(int a, int b) {
  const int ra = uf_find(uf_parent_, a);
  const int rb = uf_find(uf_parent_, b);
  if (ra != rb) uf_parent_[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
  // Ports of one node also share one across unknown.
  const auto& [oc, oi] = port_table_[static_cast<std::size_t>(a)];
  const PortKind kind = oc->port(oi).kind;
  if (kind == PortKind::Rotary || kind == PortKind::Translational) couple_kinematically(a, b, 1.0, "connection");
  else {
    const auto ka = kin_find(a).first, kb = kin_find(b).first;
    if (ka != kb) kin_parent_[static_cast<std::size_t>(std::max(ka, kb))] = std::min(ka, kb);
  }
}

std::pair<int, double> Model::kin_find(int x) {
  // Path-compressing find with the product of factors along the path.
  int root = x;
  double f = 1.0;
  while (kin_parent_[static_cast<std::size_t>(root)] != root) {
    f *= kin_factor_[static_cast<std::size_t>(root)];
    root = kin_parent_[static_cast<std::size_t>(root)];
  }
  kin_parent_[static_cast<std::size_t>(x)] = root;
  kin_factor_[static_cast<std::size_t>(x)] = f;
  return {root, f};
}

void Model::couple_kinematically(int a, int b, double ratio, const std::string& by) {
  const auto [ra, fa] = kin_find(a);  // w_a = fa * w_ra
  const auto [rb, fb] = kin_find(b);  // w_b = fb * w_rb
  if (ra == rb) {
    if (std::abs(fa - ratio * fb) > 1e-12 * std::max(std::abs(fa), 1.0)) {
      const auto& [ca, ia] = port_table_[static_cast<std::size_t>(a)];
      const auto& [cb, ib] = port_table_[static_cast<std::size_t>(b)];
      throw ModelError(fmt::format("kinematic loop through '{}': '{}.{}' and '{}.{}' are already rigidly coupled with ratio {} "
                                   "but '{}' imposes {} (the shafts would lock)", by, ca->name(), ca->port(ia).name, cb->name(),
                                   cb->port(ib).name, fa / fb, by, ratio));
    }
    return;
  }
  // Attach the higher-numbered root below the lower-numbered one.
  if (ra < rb) {
    kin_parent_[static_cast<std::size_t>(rb)] = ra;
    kin_factor_[static_cast<std::size_t>(rb)] = fa / (ratio * fb);  // w_rb = w_b / fb = w_a / (ratio fb)
  } else {
    kin_parent_[static_cast<std::size_t>(ra)] = rb;
    kin_factor_[static_cast<std::size_t>(ra)] = ratio * fb / fa;  // w_ra = w_a / fa = ratio w_b / fa
  }
}

void Model::connect_signal(const SignalOutput& out, const SignalInput& in) {
  require_not_assembled("connect a signal");
  const int gin = in.owner->port(in.index).global_id;
  const int gout = out.owner->port(out.index).global_id;
  auto it = signal_source_.find(gin);
  if (it != signal_source_.end()) {
    const auto& [oc, oi] = port_table_[static_cast<std::size_t>(it->second)];
    throw ModelError(fmt::format("signal input '{}.{}' is already connected to '{}.{}'", in.owner->name(),
                                 in.owner->port(in.index).name, oc->name(), oc->port(oi).name));
  }
  signal_source_.emplace(gin, gout);
}

void Model::add_alias(const std::string& full_alias, const detail::PortHandle& port) {
  if (aliases_.count(full_alias) != 0 || resolve_port_noexcept_check(full_alias)) {
    throw ModelError(fmt::format("port name '{}' is used twice", full_alias));
  }
  aliases_.emplace(full_alias, port);
}

bool Model::resolve_port_noexcept_check(const std::string& full) const {
  const auto dot = full.rfind('.');
  if (dot == std::string::npos) return false;
  auto it = by_name_.find(full.substr(0, dot));
  return it != by_name_.end() && it->second->find_port(full.substr(dot + 1)) != nullptr;
}

detail::PortHandle Model::resolve_port(const std::string& full) const {
  if (auto a = aliases_.find(full); a != aliases_.end()) return a->second;
  // Try every split point: component names may contain dots (hierarchy), port names may too (load ports).
  for (auto dot = full.rfind('.'); dot != std::string::npos && dot > 0; dot = full.rfind('.', dot - 1)) {
    auto it = by_name_.find(full.substr(0, dot));
    if (it == by_name_.end()) continue;
    const Component* c = it->second;
    const std::string local = full.substr(dot + 1);
    for (int i = 0; i < static_cast<int>(c->ports().size()); ++i) {
      const PortInfo& p = c->port(i);
      if (p.name != local) continue;
      detail::PortHandle h;
      h.owner = const_cast<Component*>(c);
      h.index = i;
      h.slot = p.slot;
      h.row = p.row;
      return h;
    }
    std::string names;
    for (const auto& p : c->ports()) names += (names.empty() ? "" : ", ") + p.name;
    throw ModelError(fmt::format("unknown port '{}': component '{}' ({}) has ports: {}", full, c->name(),
                                 c->type_name(), names));
  }
  throw ModelError(fmt::format("unknown port '{}': no component or subsystem port of that name", full));
}

const Component* Model::find_component(const std::string& full_name) const {
  auto it = by_name_.find(full_name);
  return it == by_name_.end() ? nullptr : it->second;
}

std::pair<int, double> Model::across(const std::string& port_across_name) const {
  auto it = across_alias_.find(port_across_name);
  if (it != across_alias_.end()) return it->second;
  // An unconnected optional heat port has no unknown: it sits at its eliminated sink's temperature.
  for (const ImplicitSink& sink : sinks_) {
    const std::string port = sink.owner->name() + "." + sink.owner->port(sink.port).name;
    if (port_across_name == port + ".T")
      throw ModelError(fmt::format("'{}' is an unconnected optional heat port: no unknown, it sits at the implicit sink's "
                                   "temperature, parameter '{}' (value_of(\"{}_sink.port.T\"))", port_across_name,
                                   params_.info(sink.param).name, port));
  }
  throw ModelError(fmt::format("model '{}' has no port across value '{}'", prefix_, port_across_name));
}

int Model::index_of(const std::string& unknown_name) const {
  auto it = unknown_by_name_.find(unknown_name);
  if (it == unknown_by_name_.end()) throw ModelError(fmt::format("model '{}' has no unknown '{}'", prefix_, unknown_name));
  return it->second;
}

// An unconnected optional heat port dissipates into a fixed temperature (Modelica's useHeatPort = false). Rather
// than a sink component with two unknowns (T = T_sink, Q_flow = the heat), the port reads the temperature as a
// parameter and its flow row is dropped; the heat stays available by name (eliminated_values).
void Model::eliminate_implicit_heat_sinks() {
  std::vector<int> set_size(port_table_.size(), 0);
  for (int g = 0; g < static_cast<int>(port_table_.size()); ++g) ++set_size[static_cast<std::size_t>(uf_find(uf_parent_, g))];
  sink_of_port_.assign(port_table_.size(), -1);
  sinks_.clear();
  eliminated_.clear();
  for (std::size_t g = 0; g < port_table_.size(); ++g) {
    const auto [c, i] = port_table_[g];
    const PortInfo& p = c->port(i);
    if (!p.optional || set_size[static_cast<std::size_t>(uf_find(uf_parent_, static_cast<int>(g)))] != 1) continue;
    const std::string sink = c->name() + "." + p.name + "_sink";
    const int param = params_.add({sink + ".T", "K", Range::positive(), "temperature the heat is dissipated at"}, p.default_across);
    sink_of_port_[g] = static_cast<int>(sinks_.size());
    sinks_.push_back({c, i, param});
    eliminated_.push_back({sink + ".port.T", "K", 300.0, p.default_across, false});
    eliminated_.push_back({sink + ".Q_flow", "W", 100.0, 0.0, false});
  }
}

void Model::build_nodes_and_indices() {
  unknowns_.clear();
  equations_.clear();
  std::vector<int> node_col(port_table_.size(), -1);
  std::vector<int> node_row(port_table_.size(), -1);
  std::vector<int> node_start_port(port_table_.size(), -1);
  initial_modes_.clear();
  root_base_.clear();
  with_roots_.clear();
  num_roots_ = 0;
  // Each cluster's unknown is the across value of one named port: the first port that proposes a start
  // value (an inertia's flange, a capacity's port), else the cluster's lowest-numbered port.
  const int n_ports = static_cast<int>(port_table_.size());
  std::vector<int> named_port(port_table_.size(), -1);
  for (int g = 0; g < n_ports; ++g) {
    const auto& [pc, pi] = port_table_[static_cast<std::size_t>(g)];
    const PortInfo& p = pc->port(pi);
    if (p.kind != PortKind::Rotary && p.kind != PortKind::Thermal && p.kind != PortKind::Translational) continue;
    int& np = named_port[static_cast<std::size_t>(kin_find(g).first)];
    if (np < 0) np = g;
    const auto& [nc, ni] = port_table_[static_cast<std::size_t>(np)];
    if (!nc->port(ni).start && p.start) np = g;
  }
  across_alias_.clear();

  for (auto& cp : components_) {
    Component& c = *cp;
    ComponentLayout& L = c.layout();
    L.col_of_slot.assign(static_cast<std::size_t>(c.num_slots()), -1);
    L.factor_of_slot.assign(static_cast<std::size_t>(c.num_slots()), 1.0);
    L.row_of_local.assign(static_cast<std::size_t>(c.num_rows()), -1);
    L.param_of_slot.assign(static_cast<std::size_t>(c.num_slots()), -1);
    L.param_base = c.num_parameters() > 0 ? c.param_base() : 0;
    L.mode_base = static_cast<int>(initial_modes_.size());
    for (const auto& m : c.modes()) initial_modes_.push_back(m.initial);
    root_base_.push_back(num_roots_);
    if (c.num_zero_crossings() > 0) with_roots_.push_back(root_base_.size() - 1);
    num_roots_ += c.num_zero_crossings();

    for (int s = 0; s < c.num_slots(); ++s) {
      const SlotInfo& si = c.slots()[static_cast<std::size_t>(s)];
      if (si.kind == SlotKind::OwnVariable) {
        const VariableInfo& v = c.variables()[static_cast<std::size_t>(si.index)];
        L.col_of_slot[static_cast<std::size_t>(s)] = static_cast<int>(unknowns_.size());
        unknowns_.push_back({c.name() + "." + v.name, v.unit, v.nominal, v.start, v.kind == VarKind::Differential});
      } else if (si.kind == SlotKind::PortAcross) {
        const PortInfo& p = c.port(si.index);
        if (const int k = sink_of_port_[static_cast<std::size_t>(p.global_id)]; k >= 0) {
          L.param_of_slot[static_cast<std::size_t>(s)] = sinks_[static_cast<std::size_t>(k)].param;
          continue;
        }
        const auto [root, f_root] = kin_find(p.global_id);
        const int named = named_port[static_cast<std::size_t>(root)];
        const double factor = f_root / kin_find(named).second;  // slot value = factor * unknown
        L.factor_of_slot[static_cast<std::size_t>(s)] = factor;
        auto& col = node_col[static_cast<std::size_t>(root)];
        if (col < 0) {
          col = static_cast<int>(unknowns_.size());
          const auto& [rc, ri] = port_table_[static_cast<std::size_t>(named)];
          const PortInfo& rp = rc->port(ri);
          unknowns_.push_back({rc->name() + "." + rp.name + "." + across_symbol(rp.kind), rp.unit, p.nominal,
                               0.0, false});
        }
        across_alias_[c.name() + "." + p.name + "." + across_symbol(p.kind)] = {col, factor};
        UnknownInfo& u = unknowns_[static_cast<std::size_t>(col)];
        u.nominal = std::max(u.nominal, p.nominal / std::abs(factor));
        if (p.start) {
          const double rep_start = *p.start / factor;  // start of the cluster's speed unknown
          int& sp = node_start_port[static_cast<std::size_t>(root)];
          if (sp >= 0) {
            const auto& [oc, oi] = port_table_[static_cast<std::size_t>(sp)];
            if (std::abs(u.start - rep_start) > 1e-12 * std::max(1.0, std::abs(u.start))) {
              throw ModelError(fmt::format("conflicting start values for '{}': {} from '{}.{}' and {} from '{}.{}' "
                                           "(after kinematic ratios)", u.name, u.start, oc->name(), oc->port(oi).name,
                                           rep_start, c.name(), p.name));
            }
          } else {
            sp = p.global_id;
            u.start = rep_start;
          }
        }
        L.col_of_slot[static_cast<std::size_t>(s)] = col;
      }
    }
    for (int r = 0; r < c.num_rows(); ++r) {
      const RowInfo& ri = c.rows()[static_cast<std::size_t>(r)];
      if (ri.kind == RowKind::PortFlow) {
        const PortInfo& p = c.port(ri.index);
        if (sink_of_port_[static_cast<std::size_t>(p.global_id)] >= 0) continue;  // the heat leaves the system
        const int root = uf_find(uf_parent_, p.global_id);
        auto& row = node_row[static_cast<std::size_t>(root)];
        if (row < 0) {
          row = static_cast<int>(equations_.size());
          const auto& [rc, ri2] = port_table_[static_cast<std::size_t>(root)];
          equations_.push_back({fmt::format("{} at {}.{}", balance_name(p.kind), rc->name(), rc->port(ri2).name)});
        }
        L.row_of_local[static_cast<std::size_t>(r)] = row;
      } else {
        L.row_of_local[static_cast<std::size_t>(r)] = static_cast<int>(equations_.size());
        equations_.push_back({c.name() + "." + ri.name});
      }
    }
  }
  // Signal inputs read the unknown of the output they are connected to.
  for (auto& cp : components_) {
    Component& c = *cp;
    for (int s = 0; s < c.num_slots(); ++s) {
      const SlotInfo& si = c.slots()[static_cast<std::size_t>(s)];
      if (si.kind != SlotKind::SignalIn) continue;
      const PortInfo& p = c.port(si.index);
      auto it = signal_source_.find(p.global_id);
      if (it == signal_source_.end()) {
        throw ModelError(fmt::format("signal input '{}.{}' [{}] is not connected", c.name(), p.name, p.unit));
      }
      const auto& [oc, oi] = port_table_[static_cast<std::size_t>(it->second)];
      c.layout().col_of_slot[static_cast<std::size_t>(s)] =
          oc->layout().col_of_slot[static_cast<std::size_t>(oc->port(oi).slot)];
    }
  }
  unknown_by_name_.clear();
  for (int i = 0; i < static_cast<int>(unknowns_.size()); ++i) unknown_by_name_.emplace(unknowns_[static_cast<std::size_t>(i)].name, i);
}

// Which local Jacobian entries (row-major, row * slots + slot) a component's residual produces, and which of them
// through y'. Probed in every combination of the component's modes (at most 64).
struct Model::LocalStructure {
  std::vector<char> structural;  // non-zero (or non-finite) at the matching probes: for the structural check
  std::vector<char> derivative;  // through y' at those probes: the differential/algebraic classification
  std::vector<char> jacobian;    // non-zero at any probe: the Jacobian pattern
};

namespace {
// Calls visit(modes) for every combination of the modes' values (odometer order), at most 64.
template <class Visit>
void for_each_mode_combination(const std::vector<ModeInfo>& declared, Visit visit) {
  std::vector<int> modes;
  for (const auto& m : declared) modes.push_back(m.min);
  for (int combos = 0; combos < 64; ++combos) {
    visit(modes);
    std::size_t k = 0;
    for (; k < modes.size(); ++k) {
      if (modes[k] < declared[k].max) { ++modes[k]; break; }
      modes[k] = declared[k].min;
    }
    if (k == modes.size()) return;
  }
}
}  // namespace

void Model::build_patterns() {
  const int n_rows = static_cast<int>(equations_.size());
  const int n_cols = static_cast<int>(unknowns_.size());
  // The matching probes: random states around the start values (the structural check's sequence, seed 12345);
  // the pattern probes add the start state itself (speeds at rest: branches at zero) and states on both sides of
  // it (sign-dependent branches such as max(u, 0)), seed 54321.
  std::mt19937_64 rng(12345), rng_pattern(54321);
  std::vector<std::pair<int, int>> structural, entries;
  std::vector<char> uses_derivative(static_cast<std::size_t>(n_cols), 0);
  for (auto& cp : components_) {
    const Component& c = *cp;
    ComponentLayout& L = cp->layout();
    const LocalStructure ls = probe_local_structure(c, rng, rng_pattern);
    const int ns = c.num_slots();
    for (int i = 0; i < c.num_rows(); ++i) {
      const int row = L.row_of_local[static_cast<std::size_t>(i)];
      for (int s = 0; s < ns; ++s) {
        const std::size_t k = static_cast<std::size_t>(i * ns + s);
        const int col = L.col_of_slot[static_cast<std::size_t>(s)];
        if (row < 0 || col < 0) continue;
        if (ls.structural[k]) structural.emplace_back(row, col);
        if (ls.derivative[k]) uses_derivative[static_cast<std::size_t>(col)] = 1;
        if (ls.jacobian[k]) entries.emplace_back(row, col);
      }
    }
    check_declared_kinds(c, ls.derivative);
  }
  for (int col = 0; col < n_cols; ++col) unknowns_[static_cast<std::size_t>(col)].differential = uses_derivative[static_cast<std::size_t>(col)] != 0;
  structural_ = SparsePattern::from_entries(n_rows, n_cols, structural);
  // Jacobian pattern: the structural non-zeros of every mode, plus the diagonal (KLU's pivots).
  for (int i = 0; i < std::min(n_rows, n_cols); ++i) entries.emplace_back(i, i);
  pattern_ = SparsePattern::from_entries(n_rows, n_cols, entries);
  for (auto& cp : components_) {
    ComponentLayout& L = cp->layout();
    const std::size_t ns = L.col_of_slot.size();
    L.jac_pos.assign(L.row_of_local.size() * ns, -1);
    for (std::size_t i = 0; i < L.row_of_local.size(); ++i)
      for (std::size_t s = 0; s < ns; ++s)
        if (L.row_of_local[i] >= 0 && L.col_of_slot[s] >= 0)
          L.jac_pos[i * ns + s] = static_cast<int>(pattern_.find(L.row_of_local[i], L.col_of_slot[s]));
  }
}

double Model::slot_start(const Component& c, int s) const {
  const ComponentLayout& L = c.layout();
  const int col = L.col_of_slot[static_cast<std::size_t>(s)];
  return col >= 0 ? unknowns_[static_cast<std::size_t>(col)].start : params_.value(L.param_of_slot[static_cast<std::size_t>(s)]);
}

double Model::slot_nominal(const Component& c, int s) const {
  const int col = c.layout().col_of_slot[static_cast<std::size_t>(s)];
  return col >= 0 ? unknowns_[static_cast<std::size_t>(col)].nominal : 0.0;  // a parameter slot stays at its value
}

Model::LocalStructure Model::probe_local_structure(const Component& c, std::mt19937_64& rng, std::mt19937_64& rng_pattern) const {
  const int ns = c.num_slots();
  const int nr = c.num_rows();
  const std::size_t n = static_cast<std::size_t>(ns * nr);
  LocalStructure out{std::vector<char>(n, 0), std::vector<char>(n, 0), std::vector<char>(n, 0)};
  std::uniform_real_distribution<double> u(0.3, 1.3);
  std::bernoulli_distribution flip(0.5);
  std::vector<double> ly(static_cast<std::size_t>(ns)), lyp(static_cast<std::size_t>(ns)), jy(n), jyp(n);
  const double* lp = params_.data() + c.layout().param_base;
  auto evaluate = [&](const std::vector<int>& modes) {
    c.local_jacobian(0.5, ly.data(), lyp.data(), lp, modes.data(), 1.0, 0.0, jy.data());
    c.local_jacobian(0.5, ly.data(), lyp.data(), lp, modes.data(), 0.0, 1.0, jyp.data());
  };
  for_each_mode_combination(c.modes(), [&](const std::vector<int>& modes) {
    for (int probe = 0; probe < 2; ++probe) {
      for (int s = 0; s < ns; ++s) {
        ly[static_cast<std::size_t>(s)] = slot_start(c, s) + slot_nominal(c, s) * u(rng);
        lyp[static_cast<std::size_t>(s)] = slot_nominal(c, s) * u(rng);
      }
      evaluate(modes);
      for (std::size_t k = 0; k < n; ++k) {
        const bool y_dep = jy[k] != 0.0 || !std::isfinite(jy[k]);
        const bool yp_dep = jyp[k] != 0.0 || !std::isfinite(jyp[k]);
        if (y_dep || yp_dep) out.structural[k] = out.jacobian[k] = 1;
        if (yp_dep) out.derivative[k] = 1;
      }
    }
    for (int probe = 0; probe < 3; ++probe) {
      for (int s = 0; s < ns; ++s) {
        const double sign = flip(rng_pattern) ? -1.0 : 1.0;
        const double offset = probe == 0 ? 0.0 : sign * slot_nominal(c, s) * u(rng_pattern);
        ly[static_cast<std::size_t>(s)] = slot_start(c, s) + offset;
        lyp[static_cast<std::size_t>(s)] = probe == 0 ? 0.0 : -sign * slot_nominal(c, s) * u(rng_pattern);
      }
      evaluate(modes);
      for (std::size_t k = 0; k < n; ++k)
        if ((jy[k] != 0.0 && std::isfinite(jy[k])) || (jyp[k] != 0.0 && std::isfinite(jyp[k]))) out.jacobian[k] = 1;
    }
  });
  return out;
}

// A component that declares an unknown algebraic but uses its derivative has a bug: say so.
void Model::check_declared_kinds(const Component& c, const std::vector<char>& derivative) const {
  const int ns = c.num_slots();
  for (int s = 0; s < ns; ++s) {
    const SlotInfo& si = c.slots()[static_cast<std::size_t>(s)];
    if (si.kind != SlotKind::OwnVariable) continue;
    const VariableInfo& v = c.variables()[static_cast<std::size_t>(si.index)];
    bool own_uses = false;
    for (int i = 0; i < c.num_rows(); ++i) own_uses = own_uses || derivative[static_cast<std::size_t>(i * ns + s)];
    if (v.kind == VarKind::Algebraic && own_uses) {
      throw ModelError(fmt::format("component '{}' ({}): variable '{}' is declared algebraic but its residual uses its "
                                   "time derivative", c.name(), c.type_name(), v.name));
    }
  }
}

void Model::check_structure() {
  const int n_rows = static_cast<int>(equations_.size());
  const int n_cols = static_cast<int>(unknowns_.size());
  // Maximum matching on the transposed view: BTF matches rows of a column-form matrix to columns.
  std::vector<SuiteSparse_long> Ap(structural_.col_ptr.begin(), structural_.col_ptr.end());
  std::vector<SuiteSparse_long> Ai(structural_.row_ind.begin(), structural_.row_ind.end());
  if (Ai.empty()) Ai.push_back(0);
  std::vector<SuiteSparse_long> match(static_cast<std::size_t>(std::max(n_rows, 1)), -1);
  std::vector<SuiteSparse_long> work(static_cast<std::size_t>(5 * std::max(n_cols, 1)));
  double work_done = 0.0;
  const SuiteSparse_long matched =
      n_cols == 0 || n_rows == 0 ? 0
                                 : btf_l_maxtrans(n_rows, n_cols, Ap.data(), Ai.data(), 0.0, &work_done, match.data(),
                                                  work.data());
  row_match_.assign(static_cast<std::size_t>(n_rows), -1);
  for (int r = 0; r < n_rows; ++r) row_match_[static_cast<std::size_t>(r)] = static_cast<int>(match[static_cast<std::size_t>(r)]);
  if (n_rows == n_cols && matched == n_rows) return;

  std::vector<char> col_matched(static_cast<std::size_t>(n_cols), 0);
  std::vector<std::string> free_eqs;
  for (int r = 0; r < n_rows; ++r) {
    const auto m = match[static_cast<std::size_t>(r)];
    if (m >= 0) col_matched[static_cast<std::size_t>(m)] = 1;
    else free_eqs.push_back(equations_[static_cast<std::size_t>(r)].name);
  }
  std::vector<std::string> free_vars;
  for (int c = 0; c < n_cols; ++c)
    if (!col_matched[static_cast<std::size_t>(c)]) free_vars.push_back(unknowns_[static_cast<std::size_t>(c)].name);
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::string msg = fmt::format("model '{}' has {} unknowns and {} equations", prefix_, n_cols, n_rows);
  if (n_rows == n_cols) msg += " but is structurally singular";
  if (!free_vars.empty()) msg += "; not determined: " + join(free_vars);
  if (!free_eqs.empty()) msg += "; equations that determine nothing new (over-determined): " + join(free_eqs);
  throw ModelError(msg);
}

void Model::assemble() { assemble_impl(true); }
void Model::assemble_unchecked() { assemble_impl(false); }

void Model::assemble_impl(bool check) {
  require_not_assembled("assemble again");
  eliminate_implicit_heat_sinks();
  build_nodes_and_indices();
  build_patterns();
  if (check) check_structure();
  build_flat_layout();
  std::size_t max_local = 0;
  for (const auto& c : components_)
    max_local = std::max(max_local, static_cast<std::size_t>(c->num_slots() * (2 + c->num_rows()) + c->num_rows()));
  scratch_size_ = max_local + 1;
  assembled_ = true;
}

Workspace Model::make_workspace() const {
  if (!assembled_) throw ModelError(fmt::format("model '{}' is not assembled: it has no workspace yet", prefix_));
  return Workspace(*this, initial_modes_, flat_rows_.size(), scratch_size_, unknowns_.size(), equations_.size());
}

namespace {
// Out of line and cold: the check sits in every residual call.
[[noreturn]] [[gnu::cold]] [[gnu::noinline]] void throw_foreign_workspace(const std::string& model, const Workspace& ws) {
  throw ModelError(fmt::format("model '{}' evaluated with a workspace of model '{}'", model, ws.model().name()));
}
}  // namespace

// A workspace's buffers are sized for its own model: another model's would be overrun.
void Model::check_owner(const Workspace& ws) const {
  if (&ws.model() != this) [[unlikely]] throw_foreign_workspace(prefix_, ws);
}

void Model::count_warning_occasion(Workspace& ws, Occasion kind, const std::function<std::string()>& where, double t,
                                   const double* y, const double* yp) const {
  check_owner(ws);
  {
    // Listening only for this evaluation: the reports are those that hold at this state.
    const WarningListener listen(*this, ws.warnings_);
    residual(ws, t, y, yp == nullptr ? ws.zero_yp_.data() : yp, ws.occasion_F_.data());
  }
  ws.warnings_.count_occasion(kind, ws.warnings_.has_pending() ? where() : std::string());
}

std::vector<double> Model::start_values() const {
  std::vector<double> y(unknowns_.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = unknowns_[i].start;
  return y;
}

std::vector<double> Model::differential_ids() const {
  std::vector<double> id(unknowns_.size());
  for (std::size_t i = 0; i < id.size(); ++i) id[i] = unknowns_[i].differential ? 1.0 : 0.0;
  return id;
}

void Model::gather(const Component& c, const double* y, const double* yp, double* ly, double* lyp) const {
  const ComponentLayout& L = c.layout();
  for (std::size_t s = 0; s < L.col_of_slot.size(); ++s) {
    const int col = L.col_of_slot[s];
    ly[s] = col >= 0 ? L.factor_of_slot[s] * y[col] : params_.value(L.param_of_slot[s]);
    lyp[s] = col >= 0 ? L.factor_of_slot[s] * yp[col] : 0.0;
  }
}

void Model::build_flat_layout() {
  flat_.clear();
  flat_cols_.clear();
  flat_rows_.clear();
  flat_jac_.clear();
  flat_fixed_.clear();
  flat_factors_.clear();
  for (const auto& cp : components_) {
    const ComponentLayout& L = cp->layout();
    const int jac_begin = static_cast<int>(flat_jac_.size());
    const int fixed_begin = static_cast<int>(flat_fixed_.size());
    const std::size_t ns = L.col_of_slot.size();
    for (std::size_t k = 0; k < L.jac_pos.size(); ++k)
      if (L.jac_pos[k] >= 0) flat_jac_.push_back({static_cast<int>(k), L.jac_pos[k], L.factor_of_slot[k % ns]});
    for (std::size_t s = 0; s < ns; ++s)
      if (L.col_of_slot[s] < 0) flat_fixed_.push_back({static_cast<int>(s), L.param_of_slot[s]});
    const FlatSlots slots{cp.get(), static_cast<int>(flat_cols_.size()), static_cast<int>(ns), static_cast<int>(flat_rows_.size()),
                          static_cast<int>(L.row_of_local.size()), L.param_base, L.mode_base, fixed_begin,
                          static_cast<int>(flat_fixed_.size()) - fixed_begin};
    flat_.push_back({slots, jac_begin, static_cast<int>(flat_jac_.size()) - jac_begin});
    // A parameter slot gathers y[0] * 0 and is then overwritten (keeps the gather loop free of branches).
    for (std::size_t s = 0; s < ns; ++s) flat_cols_.push_back(std::max(L.col_of_slot[s], 0));
    for (std::size_t s = 0; s < ns; ++s) flat_factors_.push_back(L.col_of_slot[s] >= 0 ? L.factor_of_slot[s] : 0.0);
    flat_rows_.insert(flat_rows_.end(), L.row_of_local.begin(), L.row_of_local.end());
  }
  const std::size_t n = equations_.size();
  row_source_ptr_.assign(n + 1, 0);
  for (int r : flat_rows_)
    if (r >= 0) ++row_source_ptr_[static_cast<std::size_t>(r) + 1];
  for (std::size_t i = 0; i < n; ++i) row_source_ptr_[i + 1] += row_source_ptr_[i];
  row_source_.assign(static_cast<std::size_t>(row_source_ptr_[n]), 0);
  std::vector<int> next(row_source_ptr_.begin(), row_source_ptr_.end() - 1);
  for (std::size_t k = 0; k < flat_rows_.size(); ++k)
    if (flat_rows_[k] >= 0) row_source_[static_cast<std::size_t>(next[static_cast<std::size_t>(flat_rows_[k])]++)] = static_cast<int>(k);
  group_by_type();
}

// Types in the order they first appear, each type's components in model order (the row sums keep model order,
// so the grouping changes no result).
void Model::group_by_type() {
  std::vector<std::type_index> types;
  std::vector<std::vector<FlatSlots>> members;
  for (const FlatComponent& e : flat_) {
    const std::type_index type(typeid(*e.slots.component));
    const auto it = std::find(types.begin(), types.end(), type);
    const auto k = static_cast<std::size_t>(it - types.begin());
    if (it == types.end()) {
      types.push_back(type);
      members.emplace_back();
    }
    members[k].push_back(e.slots);
  }
  batch_items_.clear();
  batch_groups_.clear();
  for (const auto& group : members) {
    batch_groups_.emplace_back(static_cast<int>(batch_items_.size()), static_cast<int>(group.size()));
    batch_items_.insert(batch_items_.end(), group.begin(), group.end());
  }
}

BatchArgs Model::batch_args(Workspace& ws, double t, const double* y, const double* yp) const {
  check_owner(ws);
  return {t, y, yp, flat_cols_.data(), flat_factors_.data(), flat_fixed_.data(), params_.data(), ws.modes_.data(),
          ws.local_r_.data(), ws.scratch_.data()};
}

void Model::residual(Workspace& ws, double t, const double* y, const double* yp, double* F) const {
  const BatchArgs args = batch_args(ws, t, y, yp);
  for (const auto& [begin, count] : batch_groups_)
    batch_items_[static_cast<std::size_t>(begin)].component->batch_residual(args, batch_items_.data() + begin, count);
  const double* local_r = args.local_r;
  // F_i = sum of its sources in component order (the same sum, in the same order, as adding them one by one).
  const std::size_t n = equations_.size();
  const int* ptr = row_source_ptr_.data();
  const int* src = row_source_.data();
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = ptr[i]; k < ptr[i + 1]; ++k) sum += local_r[src[k]];
    F[i] = sum;
  }
}

void Model::jacobian(Workspace& ws, double t, const double* y, const double* yp, double cj, double* data) const {
  const BatchArgs args = batch_args(ws, t, y, yp);
  std::fill(data, data + pattern_.nnz(), 0.0);
  for (const FlatComponent& e : flat_) {
    const int ns = e.slots.num_slots;
    double* ly = args.buf;
    double* lyp = ly + ns;
    double* lj = ly + 2 * ns;
    args.gather(e.slots, ly, lyp);
    e.slots.component->local_jacobian(t, ly, lyp, params_.data() + e.slots.param_base, args.modes + e.slots.mode_base,
                                      1.0, cj, lj);
    const JacobianEntry* entry = flat_jac_.data() + e.jac_begin;
    for (int k = 0; k < e.jac_count; ++k) data[entry[k].pos] += entry[k].factor * lj[entry[k].local];
  }
}

void Model::residual_param_derivative(Workspace& ws, double t, const double* y, const double* yp, int param,
                                      double* out) const {
  check_owner(ws);
  std::fill(out, out + equations_.size(), 0.0);
  double* buf = ws.scratch_.data();
  const int* modes = ws.modes_.data();
  for (const auto& cp : components_) {
    const Component& c = *cp;
    if (c.num_parameters() == 0 || param < c.param_base() || param >= c.param_base() + c.num_parameters()) continue;
    const ComponentLayout& L = c.layout();
    const std::size_t ns = L.col_of_slot.size();
    double* ly = buf;
    double* lyp = buf + ns;
    double* lr = buf + 2 * ns;
    gather(c, y, yp, ly, lyp);
    c.local_param_derivative(t, ly, lyp, params_.data() + L.param_base, modes + L.mode_base, param - c.param_base(), lr);
    for (std::size_t i = 0; i < L.row_of_local.size(); ++i)
      if (L.row_of_local[i] >= 0) out[L.row_of_local[i]] += lr[i];
  }
  // An eliminated sink's temperature is a parameter its component reads through a slot: dF/dT_sink is that slot's
  // column of the component's local Jacobian.
  for (const ImplicitSink& sink : sinks_) {
    if (sink.param != param) continue;
    const Component& c = *sink.owner;
    const ComponentLayout& L = c.layout();
    const std::size_t ns = L.col_of_slot.size();
    double* ly = buf;
    double* lyp = buf + ns;
    double* lj = buf + 2 * ns;
    gather(c, y, yp, ly, lyp);
    c.local_jacobian(t, ly, lyp, params_.data() + L.param_base, modes + L.mode_base, 1.0, 0.0, lj);
    const auto slot = static_cast<std::size_t>(c.port(sink.port).slot);
    for (std::size_t i = 0; i < L.row_of_local.size(); ++i)
      if (L.row_of_local[i] >= 0) out[L.row_of_local[i]] += lj[i * ns + slot];
  }
}

double Model::flow_at(Workspace& ws, const Component& c, int port, double t, const double* y, const double* yp) const {
  const ComponentLayout& L = c.layout();
  const std::size_t ns = L.col_of_slot.size();
  double* buf = ws.scratch_.data();
  gather(c, y, yp == nullptr ? ws.zero_yp_.data() : yp, buf, buf + ns);
  c.local_residual(t, buf, buf + ns, params_.data() + L.param_base, ws.modes_.data() + L.mode_base, buf + 2 * ns);
  return buf[2 * ns + static_cast<std::size_t>(c.port(port).row)];
}

double Model::flow_into(Workspace& ws, const detail::PortHandle& port, double t, const double* y, const double* yp) const {
  check_owner(ws);
  return flow_at(ws, *port.owner, port.index, t, y, yp);
}

double Model::local_value(const detail::PortHandle& port, const double* y) const {
  const ComponentLayout& L = port.owner->layout();
  const auto s = static_cast<std::size_t>(port.slot);
  return L.col_of_slot[s] >= 0 ? L.factor_of_slot[s] * y[L.col_of_slot[s]] : params_.value(L.param_of_slot[s]);
}

void Model::eliminated_values(Workspace& ws, double t, const double* y, const double* yp, double* out) const {
  check_owner(ws);
  for (std::size_t k = 0; k < sinks_.size(); ++k) {
    const ImplicitSink& sink = sinks_[k];
    out[2 * k] = params_.value(sink.param);
    out[2 * k + 1] = -flow_at(ws, *sink.owner, sink.port, t, y, yp);  // the heat the component gives off into the sink
  }
}

double Model::value_of(const std::string& name, const double* y, const double* yp, double t) const {
  if (auto it = unknown_by_name_.find(name); it != unknown_by_name_.end()) return y[it->second];
  for (std::size_t k = 0; k < eliminated_.size(); ++k) {
    if (eliminated_[k].name != name) continue;
    std::vector<double> values(eliminated_.size());
    Workspace ws = make_workspace();
    eliminated_values(ws, t, y, yp, values.data());
    return values[k];
  }
  throw ModelError(fmt::format("model '{}' has no unknown or eliminated variable '{}'", prefix_, name));
}

void Model::zero_crossings(Workspace& ws, double t, const double* y, const double* yp, double* g) const {
  check_owner(ws);
  double* buf = ws.scratch_.data();
  const int* modes = ws.modes_.data();
  for (std::size_t k : with_roots_) {
    const Component& c = *components_[k];
    const ComponentLayout& L = c.layout();
    const std::size_t ns = L.col_of_slot.size();
    gather(c, y, yp, buf, buf + ns);
    LocalView<double> v{t, buf, buf + ns, params_.data() + L.param_base, modes + L.mode_base};
    c.zero_crossings(v, g + root_base_[k]);
  }
}

std::vector<const Component*> Model::update_modes(Workspace& ws, double t, const double* y, const double* yp,
                                                  const int* direction) const {
  check_owner(ws);
  std::vector<const Component*> changed;
  double* buf = ws.scratch_.data();
  int* modes = ws.modes_.data();
  for (std::size_t k : with_roots_) {
    const Component& c = *components_[k];
    const int nz = c.num_zero_crossings();
    const int* dir = direction + root_base_[k];
    if (std::none_of(dir, dir + nz, [](int d) { return d != 0; })) continue;
    const ComponentLayout& L = c.layout();
    const std::size_t ns = L.col_of_slot.size();
    gather(c, y, yp, buf, buf + ns);
    LocalView<double> v{t, buf, buf + ns, params_.data() + L.param_base, modes + L.mode_base};
    if (c.update_modes(v, dir, modes + L.mode_base)) changed.push_back(&c);
  }
  return changed;
}

std::vector<const Component*> Model::recheck_modes(Workspace& ws, double t, const double* y, const double* yp,
                                                   const int* direction) const {
  check_owner(ws);
  std::vector<const Component*> changed;
  double* buf = ws.scratch_.data();
  int* modes = ws.modes_.data();
  const std::vector<int> none(static_cast<std::size_t>(std::max(num_roots_, 1)), 0);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = *components_[k];
    if (c.modes().empty()) continue;
    const int* dir = (direction != nullptr ? direction : none.data()) + root_base_[k];
    const ComponentLayout& L = c.layout();
    const std::size_t ns = L.col_of_slot.size();
    gather(c, y, yp, buf, buf + ns);
    LocalView<double> v{t, buf, buf + ns, params_.data() + L.param_base, modes + L.mode_base};
    if (c.recheck_modes(v, dir, modes + L.mode_base)) changed.push_back(&c);
  }
  return changed;
}

std::vector<ModeChange> Model::mode_changes_since(const Workspace& ws, const std::vector<int>& before) const {
  check_owner(ws);
  const std::vector<int>& modes = ws.modes_;
  std::vector<ModeChange> out;
  for (const auto& cp : components_) {
    const auto& declared = cp->modes();
    const int base = cp->layout().mode_base;
    for (std::size_t k = 0; k < declared.size(); ++k) {
      const auto i = static_cast<std::size_t>(base) + k;
      if (i < before.size() && before[i] != modes[i]) out.push_back({cp->name(), declared[k].name, before[i], modes[i]});
    }
  }
  return out;
}

std::string Model::zero_crossing_name(int k) const {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const int base = root_base_[i];
    if (k >= base && k < base + components_[i]->num_zero_crossings())
      return fmt::format("{} zero crossing {}", components_[i]->name(), k - base);
  }
  return fmt::format("zero crossing {}", k);
}

}  // namespace edrive
