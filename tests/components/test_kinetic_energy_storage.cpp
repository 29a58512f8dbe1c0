// Component::kinetic_energy_storage: the bodies that store kinetic energy say which inertia (or mass) and which
// speed, and the energy the vehicle sums from that is 1/2 J w^2 (1/2 m v^2) by hand; components that store none
// say so; the kinetic work meters attach to every body that reports storage, whatever its type.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "components/rotary/damper.h"
#include "components/rotary/inertia.h"
#include "components/signal/constant.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/side_shaft.h"
#include "components/vehicle/tyre.h"
#include "components/vehicle/vehicle_body.h"
#include "lib/model.h"
#include "models/vehicle/handle_names.h"
#include "models/vehicle/kinetic_work_meters.h"
#include "models/vehicle/stored_energy.h"

namespace edrive {
namespace {

// The model's state with the given port at `value` (through its cluster factor), everything else 0.
std::vector<double> state_with(const Model& m, const detail::PortHandle& port, double value) {
  std::vector<double> y(static_cast<std::size_t>(m.size()), 0.0);
  const auto [col, f] = m.across(vehicle::across_name(port));
  y[static_cast<std::size_t>(col)] = value / f;
  return y;
}

TEST(KineticEnergyStorage, InertiaHalfJOmegaSquared) {
  // J = 0.5 kg m2 at 10 rad/s: 0.5 * 0.5 * 10^2 = 25 J.
  Model m("m");
  auto& J = m.add<Inertia>("J", 0.5);
  m.assemble_unchecked();
  const auto storage = J.kinetic_energy_storage();
  ASSERT_TRUE(storage.has_value());
  EXPECT_EQ(storage->speed.slot, J.flange_a.slot);
  EXPECT_DOUBLE_EQ(vehicle::StoredEnergy(m, {}).kinetic_J(state_with(m, J.flange_a, 10.0).data()), 25.0);
}

TEST(KineticEnergyStorage, RigidWheelRotationOnly) {
  // J = 1.8 kg m2 at 20 rad/s (6.72 m/s at r = 0.336 m): 0.5 * 1.8 * 400 = 360 J; the mass is the body's.
  Model m("m");
  auto& w = m.add<RigidWheel>("wheel", 0.336, 1.8);
  m.assemble_unchecked();
  EXPECT_DOUBLE_EQ(vehicle::StoredEnergy(m, {}).kinetic_J(state_with(m, w.hub, 20.0).data()), 360.0);
}

TEST(KineticEnergyStorage, TyreRotationAtTheHubSpeed) {
  // J = 2 kg m2 at the hub's 15 rad/s: 0.5 * 2 * 225 = 225 J; the road speed (slip) moves no mass of the tyre.
  TyreSpec spec;
  spec.J_kg_m2 = 2.0;
  Model m("m");
  auto& t = m.add<Tyre>("tyre", spec);
  m.assemble_unchecked();
  std::vector<double> y = state_with(m, t.hub, 15.0);
  y[static_cast<std::size_t>(m.across(vehicle::across_name(t.road)).first)] = 4.0;
  EXPECT_DOUBLE_EQ(vehicle::StoredEnergy(m, {}).kinetic_J(y.data()), 225.0);
}

TEST(KineticEnergyStorage, VehicleBodyHalfMVSquared) {
  // m = 2500 kg at 10 m/s (36 km/h): 0.5 * 2500 * 100 = 125 kJ.
  Model m("m");
  auto& b = m.add<VehicleBody>("body");
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, b.slope);
  m.assemble_unchecked();
  EXPECT_DOUBLE_EQ(vehicle::StoredEnergy(m, {}).kinetic_J(state_with(m, b.road, 10.0).data()), 125e3);
}

TEST(KineticEnergyStorage, SideShaftStoresSpringEnergyOnly) {
  // c = 200 N m/deg = 11459.156 N m/rad twisted by 0.01 rad: 0.5 * 11459.156 * 1e-4 = 0.572958 J; no kinetic energy.
  Model m("m");
  auto& s = m.add<SideShaft>("shaft");
  m.assemble_unchecked();
  EXPECT_FALSE(s.kinetic_energy_storage().has_value());
  std::vector<double> y(static_cast<std::size_t>(m.size()), 0.0);
  y[static_cast<std::size_t>(m.index_of("m.shaft.phi"))] = 0.01;
  const vehicle::StoredEnergy E(m, {&s});
  EXPECT_NEAR(E.spring_J(y.data()), 0.5 * 200.0 * 180.0 / std::numbers::pi * 1e-4, 1e-12);
  EXPECT_DOUBLE_EQ(E.kinetic_J(y.data()), 0.0);
}

TEST(KineticEnergyStorage, WorkMetersAttachToEveryStoringBody) {
  // An inertia, a damper (no storage) and a body: two meters, on the inertia's flange and the body's road.
  Model m("car");
  m.add<Inertia>("rotor", 0.072);
  m.add<Damper>("drag", 1.0);
  auto& b = m.add<VehicleBody>("body");
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, b.slope);
  const auto meters = vehicle::add_kinetic_work_meters(m);
  ASSERT_EQ(meters.size(), 2u);
  EXPECT_EQ(meters[0].work, "car.e_kinetic_rotor.E");
  EXPECT_EQ(meters[1].work, "car.e_kinetic_body.E");
  EXPECT_DOUBLE_EQ(m.parameters().value(meters[0].meter_inertia), 0.072);
  EXPECT_DOUBLE_EQ(m.parameters().value(meters[1].meter_inertia), 2500.0);
  // The copies follow a changed inertia before a run.
  m.parameters().set("car.rotor.J", 0.1);
  vehicle::copy_inertias_into_meters(m.parameters(), meters);
  EXPECT_DOUBLE_EQ(m.parameters().value("car.e_kinetic_rotor.J"), 0.1);
}

}  // namespace
}  // namespace edrive
