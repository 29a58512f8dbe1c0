#include "lib/system.h"

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/model.h"

namespace edrive {

namespace {
const char* kind_name(PortKind k) {
  switch (k) {
    case PortKind::Rotary: return "rotary";
    case PortKind::Thermal: return "thermal";
    case PortKind::Translational: return "translational";
    case PortKind::SignalInput: return "signal input";
    case PortKind::SignalOutput: return "signal output";
  }
  return "?";
}

std::string port_name(const detail::PortHandle& h) {
  return h.owner->name() + "." + h.owner->port(h.index).name;
}
}  // namespace

void System::connect_physical(const detail::PortHandle& a, const detail::PortHandle& b) {
  if (!a.valid() || !b.valid()) throw ModelError("connect: a port handle is empty (component not constructed?)");
  if (&a.owner->model() != model_ || &b.owner->model() != model_) {
    throw ModelError(fmt::format("connect({}, {}): a port belongs to another model", port_name(a), port_name(b)));
  }
  model_->require_not_assembled("connect " + port_name(a) + " to " + port_name(b));
  model_->union_ports(a.owner->port(a.index).global_id, b.owner->port(b.index).global_id);
}

void System::connect(const SignalOutput& out, const SignalInput& in) {
  if (!out.valid() || !in.valid()) throw ModelError("connect: a signal handle is empty");
  if (&out.owner->model() != model_ || &in.owner->model() != model_) {
    throw ModelError(fmt::format("connect({}, {}): a port belongs to another model", port_name(out), port_name(in)));
  }
  model_->connect_signal(out, in);
}

void System::connect(const LoadOutput& out, const LoadInput& in) {
  connect(out.radial, in.radial);
  connect(out.axial, in.axial);
}

void System::connect(const std::string& a, const std::string& b) {
  auto resolve = [&](const std::string& n) {
    // Relative to this scope first, then as a full name.
    try {
      return model_->resolve_port(full_name(n));
    } catch (const ModelError&) {
      if (prefix_.empty()) throw;
      try {
        return model_->resolve_port(n);
      } catch (const ModelError&) {
      }
      throw;  // the relative lookup's message names the port in this scope
    }
  };
  const detail::PortHandle pa = resolve(a);
  const detail::PortHandle pb = resolve(b);
  const PortKind ka = pa.owner->port(pa.index).kind;
  const PortKind kb = pb.owner->port(pb.index).kind;
  if ((ka == PortKind::Rotary || ka == PortKind::Thermal || ka == PortKind::Translational) && ka == kb) {
    connect_physical(pa, pb);
    return;
  }
  if (ka == PortKind::SignalOutput && kb == PortKind::SignalInput) {
    connect(SignalOutput{pa}, SignalInput{pb});
    return;
  }
  if (ka == PortKind::SignalInput && kb == PortKind::SignalOutput) {
    connect(SignalOutput{pb}, SignalInput{pa});
    return;
  }
  throw ModelError(fmt::format("cannot connect '{}' ({}) to '{}' ({})", port_name(pa), kind_name(ka),
                               port_name(pb), kind_name(kb)));
}

Subsystem::Subsystem(System& parent, const std::string& name) : System(&parent.model(), parent.full_name(name)) {}

void Subsystem::register_alias(const std::string& outer_name, const detail::PortHandle& inner) {
  model_->add_alias(full_name(outer_name), inner);
}

}  // namespace edrive
