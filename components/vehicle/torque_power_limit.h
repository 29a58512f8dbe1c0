// The constant-torque / constant-power limit of a drive: min(T_max, P_max / |w|) for a machine's torque at speed
// |w| [rad/s] (or, with a force and a speed, a vehicle's tractive force). One definition for the e-machine's
// envelope, the VCU's torque request and regeneration cap, and the driver's feed-forward (erad2450.md "Full
// vehicle": 626 N m, 245 kW). An exact value branch: continuous, with a kink at the corner speed P_max / T_max.
#pragma once

namespace edrive::vehicle {

template <class S, class A, class B>
S torque_power_limit(const S& abs_speed, const A& limit, const B& power) {
  return limit * abs_speed <= power ? S(limit) : S(power / abs_speed);
}

}  // namespace edrive::vehicle
