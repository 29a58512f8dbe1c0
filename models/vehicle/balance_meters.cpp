#include "models/vehicle/balance_meters.h"

#include "components/signal/integrator.h"
#include "components/signal/sum.h"
#include "models/vehicle/energy_meters.h"
#include "models/vehicle/handle_names.h"

namespace edrive::vehicle {

namespace {

// The integral of a signal: the name of the Integrator's state.
std::string integrate(Model& m, const std::string& name, const SignalOutput& u) {
  auto& I = m.add<Integrator>(name, 1.0, 0.0, 1e5);
  m.connect(u, I.u);
  return unknown_name(I.y);
}

// u1 + u2 as a Sum block; its output's name is kept for the tolerances.
SignalOutput sum(Model& m, const std::string& name, const SignalOutput& u1, const SignalOutput& u2, BalanceMeters& out) {
  auto& s = m.add<Sum>(name);
  m.connect(u1, s.u1);
  m.connect(u2, s.u2);
  out.power_sums.push_back(unknown_name(s.y));
  return s.y;
}

// The losses and the distance: integrators of a signal each.
void add_loss_meters(Model& m, const VehicleGearbox& gearbox, const WheelsAndBrakes& wheels, const Driveline& driveline,
                     const Battery& battery, BalanceMeters& out) {
  out.gearbox_loss = integrate(m, "e_gearbox_loss", gearbox.loss_heat->Q_flow);
  out.road_loss = integrate(m, "e_road_loss", wheels.body->P_loss);
  out.machine_loss = integrate(m, "e_machine_loss", driveline.machine->P_loss);
  out.battery_loss = integrate(m, "e_battery_loss", battery.P_loss);
  const auto& b = wheels.brake;
  const SignalOutput front = sum(m, "brake_front_power", b[0]->P_loss, b[1]->P_loss, out);
  const SignalOutput rear = sum(m, "brake_rear_power", b[2]->P_loss, b[3]->P_loss, out);
  out.brake_front = integrate(m, "e_brake_front", front);
  out.brake_rear = integrate(m, "e_brake_rear", rear);
  const SignalOutput shafts = sum(m, "side_shaft_damping", driveline.side_shaft_l->P_loss, driveline.side_shaft_r->P_loss, out);
  out.side_shaft_damping = integrate(m, "e_side_shaft_damping", shafts);
  out.distance = integrate(m, "distance", wheels.body->v_out);
}

// Slope work, and the battery and hub powers split by sign.
void add_work_meters(Model& m, const WheelsAndBrakes& wheels, const Driveline& driveline, BalanceMeters& out) {
  auto& slope_work = m.add<ProductIntegrator>("e_slope");
  m.connect(wheels.body->F_slope, slope_work.u1);
  m.connect(wheels.body->v_out, slope_work.u2);
  out.slope = unknown_name(slope_work.y);
  auto& batt_split = m.add<SignSplitIntegrator>("e_battery_split");
  m.connect(driveline.machine->P_el, batt_split.u);
  out.discharge = unknown_name(batt_split.pos);
  out.regen = unknown_name(batt_split.neg);
  const SignalOutput hubs = sum(m, "hub_power", driveline.hub_power_l->power, driveline.hub_power_r->power, out);
  auto& wheel_split = m.add<SignSplitIntegrator>("e_wheel_split");
  m.connect(hubs, wheel_split.u);
  out.wheel_drive = unknown_name(wheel_split.pos);
  out.wheel_brake = unknown_name(wheel_split.neg);
}

}  // namespace

BalanceMeters add_balance_meters(Model& model, const VehicleGearbox& gearbox, const WheelsAndBrakes& wheels,
                                 const Driveline& driveline, const Battery& battery) {
  BalanceMeters out;
  add_loss_meters(model, gearbox, wheels, driveline, battery, out);
  add_work_meters(model, wheels, driveline, out);
  out.battery = unknown_name(battery.E);
  out.kinetic = add_kinetic_work_meters(model);
  if (!wheels.slip_power.empty()) {
    const SignalOutput slip = sum(model, "tyre_slip_power", wheels.slip_power[0], wheels.slip_power[1], out);
    out.tyre_slip = integrate(model, "e_tyre_slip", slip);
  }
  return out;
}

}  // namespace edrive::vehicle
