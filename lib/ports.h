// Port handles. A port is declared by a component and referred to by these small value types.
// Each physical port kind is its own type, so connect() of two different kinds does not compile.
//
// Sign convention (Modelica): the through variable of a port is positive when it flows INTO the
// component. A component adds its flow into each port to the node balance "sum of flows = 0".
#pragma once

namespace edrive {

class Component;

enum class PortKind { Rotary, Thermal, Translational, SignalInput, SignalOutput };

namespace detail {
struct PortHandle {
  Component* owner = nullptr;
  int index = -1;  // position in the owner's port table
  int slot = -1;   // local slot of the across value (or of the signal value)
  int row = -1;    // local residual row of the flow contribution (or of the output equation)
  bool valid() const { return owner != nullptr; }
};
}  // namespace detail

// Rotary flange: angular speed w [rad/s] across, torque [N m] through.
struct RotaryPort : detail::PortHandle {};
// Heat port: temperature T [K] across, heat flow [W] through.
struct ThermalPort : detail::PortHandle {};
// Translational flange (vehicle body, tyre contact): velocity v [m/s] across, force [N] through.
struct TranslationalPort : detail::PortHandle {};
// Causal real signal read by the owning component.
struct SignalInput : detail::PortHandle {};
// Causal real signal written by the owning component (owns an algebraic unknown and its equation).
struct SignalOutput : detail::PortHandle {};

// Bearing load port: radial and axial force [N] as signals.
struct LoadInput {
  SignalInput radial;
  SignalInput axial;
};
struct LoadOutput {
  SignalOutput radial;
  SignalOutput axial;
};

// Trait: which port types are physical (connection sets with across/through semantics).
template <class P>
inline constexpr bool is_physical_port_v = false;
template <>
inline constexpr bool is_physical_port_v<RotaryPort> = true;
template <>
inline constexpr bool is_physical_port_v<ThermalPort> = true;
template <>
inline constexpr bool is_physical_port_v<TranslationalPort> = true;

template <class P>
concept PhysicalPort = is_physical_port_v<P>;

}  // namespace edrive
