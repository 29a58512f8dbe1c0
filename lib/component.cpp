#include "lib/component.h"

#include <cmath>

#include <fmt/format.h>

#include "lib/effect.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/warning_listener.h"

namespace edrive {

WarningLog* Component::listening_warning_log() const { return WarningListener::log_for(*model_); }

double Component::value(ParamRef p) const { return model_->parameters().value(param_base_ + p.local); }

Component::Component(const ComponentContext& ctx) : model_(ctx.model), name_(ctx.full_name) {
  if (model_ == nullptr) throw ModelError("component '" + name_ + "' constructed without a model");
}

const PortInfo* Component::find_port(const std::string& local_name) const {
  for (const auto& p : ports_)
    if (p.name == local_name) return &p;
  return nullptr;
}

VarRef Component::variable(const std::string& name, const std::string& unit, VarKind kind, double nominal,
                           double start) {
  if (!(nominal > 0.0)) throw ModelError(fmt::format("component '{}': variable '{}' needs a positive nominal", name_, name));
  vars_.push_back({name, unit, kind, nominal, start});
  const int slot = static_cast<int>(slots_.size());
  slots_.push_back({SlotKind::OwnVariable, static_cast<int>(vars_.size()) - 1});
  return VarRef{slot};
}

EqRef Component::equation(const std::string& name) {
  eq_names_.push_back(name);
  const int row = static_cast<int>(rows_.size());
  rows_.push_back({RowKind::OwnEquation, static_cast<int>(eq_names_.size()) - 1, name});
  return EqRef{row};
}

ParamRef Component::parameter(const std::string& name, const std::string& unit, double value, Range range,
                              const std::string& description) {
  const int global = model_->parameters().add({name_ + "." + name, unit, range, description}, value);
  if (param_base_ < 0) param_base_ = global;
  if (global != param_base_ + num_params_) {
    throw ModelError(fmt::format("component '{}': parameters must be declared in its own constructor", name_));
  }
  return ParamRef{num_params_++};
}

ParamRef Component::effect(const std::string& id) {
  const EffectDeclaration* d = EffectCatalogue::instance().find(id);
  if (d == nullptr) throw ModelError(fmt::format("component '{}': effect '{}' is not declared (EDRIVE_DECLARE_EFFECT)", name_, id));
  const ParamRef ref = parameter("effect." + id, "1", 0.0, d->admissible, d->law);
  model_->parameters().mark_effect(param_base_ + ref.local, *d);
  return ref;
}

ModeRef Component::mode(const std::string& name, int initial, int min, int max) {
  modes_.push_back({name, initial, min, max});
  return ModeRef{static_cast<int>(modes_.size()) - 1};
}

template <class P>
P Component::physical_port(const std::string& name, PortKind kind, const std::string& unit, double nominal,
                           std::optional<double> start, bool optional, double default_across) {
  if (find_port(name) != nullptr) throw ModelError(fmt::format("component '{}': port '{}' declared twice", name_, name));
  PortInfo info;
  info.name = name;
  info.kind = kind;
  info.unit = unit;
  info.nominal = nominal;
  info.start = start;
  info.optional = optional;
  info.default_across = default_across;
  info.slot = static_cast<int>(slots_.size());
  info.row = static_cast<int>(rows_.size());
  const int index = static_cast<int>(ports_.size());
  slots_.push_back({SlotKind::PortAcross, index});
  rows_.push_back({RowKind::PortFlow, index, name});
  ports_.push_back(info);
  ports_.back().global_id = model_->register_port(this, index);
  P handle;
  handle.owner = this;
  handle.index = index;
  handle.slot = info.slot;
  handle.row = info.row;
  return handle;
}

RotaryPort Component::rotary_port(const std::string& name, std::optional<double> start_w) {
  return physical_port<RotaryPort>(name, PortKind::Rotary, "rad/s", 1.0, start_w, false, 0.0);
}

ThermalPort Component::thermal_port(const std::string& name, std::optional<double> start_T) {
  return physical_port<ThermalPort>(name, PortKind::Thermal, "K", 300.0, start_T, false, 0.0);
}

ThermalPort Component::optional_heat_port(const std::string& name, double default_T_K) {
  return physical_port<ThermalPort>(name, PortKind::Thermal, "K", 300.0, std::nullopt, true, default_T_K);
}

TranslationalPort Component::translational_port(const std::string& name, std::optional<double> start_v) {
  return physical_port<TranslationalPort>(name, PortKind::Translational, "m/s", 1.0, start_v, false, 0.0);
}

SignalInput Component::signal_input(const std::string& name, const std::string& unit, double nominal) {
  if (find_port(name) != nullptr) throw ModelError(fmt::format("component '{}': port '{}' declared twice", name_, name));
  PortInfo info;
  info.name = name;
  info.kind = PortKind::SignalInput;
  info.unit = unit;
  info.nominal = nominal;
  info.slot = static_cast<int>(slots_.size());
  const int index = static_cast<int>(ports_.size());
  slots_.push_back({SlotKind::SignalIn, index});
  ports_.push_back(info);
  ports_.back().global_id = model_->register_port(this, index);
  SignalInput h;
  h.owner = this;
  h.index = index;
  h.slot = info.slot;
  return h;
}

SignalOutput Component::signal_output(const std::string& name, const std::string& unit, double nominal,
                                      double start, VarKind kind) {
  if (find_port(name) != nullptr) throw ModelError(fmt::format("component '{}': port '{}' declared twice", name_, name));
  const VarRef var = variable(name, unit, kind, nominal, start);
  PortInfo info;
  info.name = name;
  info.kind = PortKind::SignalOutput;
  info.unit = unit;
  info.nominal = nominal;
  info.slot = var.slot;
  info.own_var = static_cast<int>(vars_.size()) - 1;
  info.row = static_cast<int>(rows_.size());
  const int index = static_cast<int>(ports_.size());
  rows_.push_back({RowKind::SignalOut, index, name + " output"});
  ports_.push_back(info);
  ports_.back().global_id = model_->register_port(this, index);
  SignalOutput h;
  h.owner = this;
  h.index = index;
  h.slot = info.slot;
  h.row = info.row;
  return h;
}

LoadInput Component::load_input(const std::string& name) {
  return {signal_input(name + ".radial", "N", 1000.0), signal_input(name + ".axial", "N", 1000.0)};
}

LoadOutput Component::load_output(const std::string& name) {
  return {signal_output(name + ".radial", "N", 1000.0), signal_output(name + ".axial", "N", 1000.0)};
}

void Component::rigid(const RotaryPort& a, const RotaryPort& b) {
  model_->union_ports(ports_.at(static_cast<std::size_t>(a.index)).global_id,
                      ports_.at(static_cast<std::size_t>(b.index)).global_id);
}

void Component::kinematic_ratio(const RotaryPort& a, const RotaryPort& b, double ratio) {
  if (!std::isfinite(ratio) || ratio == 0.0)
    throw ModelError(fmt::format("component '{}': kinematic ratio must be finite and non-zero (got {})", name_, ratio));
  model_->couple_kinematically(ports_.at(static_cast<std::size_t>(a.index)).global_id,
                               ports_.at(static_cast<std::size_t>(b.index)).global_id, ratio, name_);
}

void Component::kinematic_ratio(const TranslationalPort& a, const RotaryPort& b, double ratio) {
  if (!std::isfinite(ratio) || ratio == 0.0)
    throw ModelError(fmt::format("component '{}': kinematic ratio must be finite and non-zero (got {})", name_, ratio));
  model_->couple_kinematically(ports_.at(static_cast<std::size_t>(a.index)).global_id,
                               ports_.at(static_cast<std::size_t>(b.index)).global_id, ratio, name_);
}

}  // namespace edrive
