// The full names of the values behind a component's handles, as the model's results and Model::across() know
// them, so that a model reads what it built through the handles instead of spelling names.
#pragma once

#include <string>

#include "lib/component.h"

namespace edrive::vehicle {

// A port's across value: "<component>.<port>.w" (rotary), ".v" (translational), ".T" (thermal).
inline std::string across_name(const detail::PortHandle& port) {
  const PortInfo& p = port.owner->port(port.index);
  const char* symbol = p.kind == PortKind::Thermal ? "T" : p.kind == PortKind::Translational ? "v" : "w";
  return port.owner->name() + "." + p.name + "." + symbol;
}

// The unknown a signal output owns: "<component>.<output>".
inline std::string unknown_name(const SignalOutput& out) { return out.owner->name() + "." + out.owner->port(out.index).name; }

// A component's own unknown: "<component>.<variable>".
inline std::string unknown_name(const Component& c, VarRef var) {
  const SlotInfo& slot = c.slots().at(static_cast<std::size_t>(var.slot));
  return c.name() + "." + c.variables().at(static_cast<std::size_t>(slot.index)).name;
}

}  // namespace edrive::vehicle
