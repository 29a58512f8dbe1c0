// The eRAD2450 SUV on driving cycles (issue 7 items 2-3): kinematics and tracking on the WLTC, road load in a
// cruise, a coast-down against a hand integration, the energy balance over the cycle, the regeneration limits,
// physical vs map-based gearbox, bad cycle input, and the `edrive cycle` command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "lib/grid_table.h"
#include "models/erad2450/erad2450_vehicle.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/vehicle/drive_cycle.h"
#include "models/vehicle/dwell_classification.h"
#include "tests/test_support.h"

namespace edrive::erad2450 {
namespace {

const std::string kModels = std::string(EDRIVE_SOURCE_DIR) + "/models";

using test::expect_error;

const gearbox::GearboxSpec& spec() {
  static const gearbox::GearboxSpec s = gearbox::read_gearbox_spec(kModels + "/erad2450/erad2450.json");
  return s;
}

const Table3D& loss_table() {
  static const Table3D t = generate_vehicle_loss_table(spec());
  return t;
}

const vehicle::DriveCycle& wltc() {
  static const vehicle::DriveCycle c = vehicle::load_drive_cycle("wltc", kModels);
  return c;
}

// The WLTC runs are shared by the tests (one physical, one map-based: ~1 s each).
const CycleResult& wltc_run(GearboxVariant gearbox) {
  static std::map<GearboxVariant, std::unique_ptr<CycleResult>> runs;
  auto& slot = runs[gearbox];
  if (!slot) {
    VehicleOptions o;
    o.gearbox = gearbox;
    if (gearbox == GearboxVariant::Map) o.loss_table = loss_table();
    Erad2450Vehicle car(spec(), wltc(), o);
    slot = std::make_unique<CycleResult>(car.simulate());
    std::printf("[ WLTC %s ] %d unknowns, %ld steps, wall %.3f s; distance %.4f km, RMS error %.3f km/h, loss %.2f Wh, oil max %.2f C\n",
                thermal::to_string(gearbox).c_str(), slot->unknowns, slot->stats.steps, slot->wall_s, slot->distance_km, slot->speed_rms_error_kmh,
                slot->loss_energy_Wh, slot->oil_temp_max_C);
  }
  return *slot;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("edrive_cycle_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

// --- cycle input ---------------------------------------------------------------------------------------------------

TEST(CycleInput, BundledCyclesMatchTheRegulationFigures) {
  // models/cycles/README.md: WLTC class 3b 1800 s, 23.266 km, max 131.3 km/h; NEDC 1180 s, 11.028 km, max 120 km/h
  // (trapezoid rule on the 1 Hz samples).
  const auto& w = wltc();
  EXPECT_DOUBLE_EQ(w.duration_s(), 1800.0);
  EXPECT_NEAR(w.distance_km(), 23.266, 0.0005);
  EXPECT_DOUBLE_EQ(w.max_speed_kmh(), 131.3);
  EXPECT_EQ(w.name, "wltc");
  const auto n = vehicle::load_drive_cycle("NEDC", kModels);
  EXPECT_DOUBLE_EQ(n.duration_s(), 1180.0);
  EXPECT_NEAR(n.distance_km(), 11.028, 0.0005);
  EXPECT_DOUBLE_EQ(n.max_speed_kmh(), 120.0);
  EXPECT_FALSE(n.has_slope());
  // Central-difference acceleration: at a sample between a 0 and a 2 m/s step over 2 s: 1 m/s2.
  vehicle::DriveCycle c;
  c.time_s = {0, 1, 2};
  c.speed_kmh = {0, 3.6, 7.2};
  EXPECT_NEAR(c.acceleration_m_s2()[1], 1.0, 1e-12);
}

TEST(CycleInput, BadFilesGiveErrorsNamingFileAndLine) {
  const auto missing = write_temp("missing.csv", "time_s,speed\n0,0\n1,1\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(missing); }, {missing, ":1:", "missing column 'speed_kmh'"});
  const auto unsorted = write_temp("unsorted.csv", "time_s,speed_kmh\n0,0\n2,1\n1,2\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(unsorted); }, {unsorted + ":4:", "does not increase"});
  const auto negative = write_temp("negative.csv", "time_s,speed_kmh\n0,0\n1,-3\n2,2\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(negative); }, {negative + ":3:", "negative"});
  const auto nan = write_temp("nan.csv", "time_s,speed_kmh,slope_pct\n0,0,0\n1,1,0\n2,nan,0\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(nan); }, {nan + ":4:", "speed_kmh"});
  const auto text = write_temp("text.csv", "time_s,speed_kmh\n0,0\n1,fast\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(text); }, {text + ":3:", "speed_kmh"});
  const auto slope = write_temp("slope.csv", "time_s,speed_kmh,slope_pct\n0,0,0\n1,1,150\n");
  expect_error<InputError>([&] { vehicle::read_drive_cycle(slope); }, {slope + ":3:", "slope_pct"});
  expect_error<InputError>([&] { vehicle::load_drive_cycle("/no/such/cycle.csv", kModels); }, {"/no/such/cycle.csv"});
}

TEST(CycleDwell, CellsSumToTheTrapezoidAndSplitDriveFromCoast) {
  // Four samples 1 s apart: drive at 100 N m / 500 rpm, then coast at -900 N m / 1000 rpm.
  // Trapezoid weights 0.5, 1, 1, 0.5 s; loss 3600 W = 1 Wh per second.
  const std::vector<double> t = {0, 1, 2, 3}, T = {100, 100, -900, -900}, n = {500, 500, 1000, 1000};
  const std::map<std::string, std::vector<double>> L = {{"total", {3600, 3600, 3600, 3600}}};
  const auto d = vehicle::classify_dwell(t, T, n, L);
  EXPECT_DOUBLE_EQ(d.torque_edges_Nm.back(), 900.0);
  EXPECT_DOUBLE_EQ(d.speed_edges_rpm.back(), 1000.0);
  EXPECT_NEAR(d.drive.energy_Wh.at("total")[1][5], 1.5, 1e-12);  // 100 N m in class 100..190, 500 rpm in 500..600
  EXPECT_NEAR(d.coast.energy_Wh.at("total")[9][9], 1.5, 1e-12);  // the top edges fall in the last class
  EXPECT_NEAR(d.total_Wh("total"), 3.0, 1e-12);
  EXPECT_NEAR(d.drive.time_s[1][5] + d.coast.time_s[9][9], 3.0, 1e-12);
}

// --- vehicle on the WLTC -------------------------------------------------------------------------------------------

TEST(Erad2450Vehicle, WltcKinematicsDistanceAndTracking) {
  const auto& r = wltc_run(GearboxVariant::Physical);
  // Mean wheel speed from the cycle: 23 266 m / 1800 s / 0.336 m = 38.468 rad/s = 367.35 rpm (x 30/pi).
  const double n_hand = wltc().distance_km() * 1000.0 / wltc().duration_s() / 0.336 * 30.0 / std::numbers::pi;
  EXPECT_NEAR(n_hand, 367.35, 0.05);
  EXPECT_NEAR(r.mean_output_speed_rpm / n_hand, 1.0, 0.005);
  EXPECT_NEAR(r.distance_km / 23.266, 1.0, 0.005);
  EXPECT_LT(r.speed_rms_error_kmh, 1.0);
  EXPECT_GT(r.mean_abs_output_torque_Nm, 0.0);
  EXPECT_GT(r.oil_temp_max_C, 25.0);
  EXPECT_NEAR(r.oil_temp_min_C, 25.0, 0.01);
}

TEST(Erad2450Vehicle, WltcEnergyBalanceClosesWithEveryTermReported) {
  const auto& e = wltc_run(GearboxVariant::Physical).energy;
  std::printf("[ WLTC balance, kJ ] battery %.4f (discharge %.4f, regen %.4f) = batt loss %.4f + machine %.4f + gearbox %.4f + "
              "shafts %.5f + brakes %.4f/%.4f + road %.4f + tyre slip %.4f + slope %.4f + kinetic %.5f + spring %.6f; residual %.3e (%.2e)\n",
              e.battery_J / 1e3, e.battery_discharge_J / 1e3, e.battery_regen_J / 1e3, e.battery_loss_J / 1e3, e.machine_loss_J / 1e3,
              e.gearbox_loss_J / 1e3, e.side_shaft_damping_J / 1e3, e.brake_front_J / 1e3, e.brake_rear_J / 1e3, e.road_loss_J / 1e3,
              e.tyre_slip_J / 1e3, e.slope_J / 1e3, e.kinetic_change_J / 1e3, e.spring_change_J / 1e3, e.residual_J / 1e3, e.relative_error);
  // Every flow is metered by the same integrator, so the balance closes to the corrector's tolerance, far below
  // the 1e-4; the kinetic term is the metered work, and the state-based change (the car starts and ends
  // at rest: 0) differs from it by the integration error of the quadratic invariant, ~6e-4 of the discharge at
  // the default rtol 1e-4 (it falls with rtol: CycleErrorsFallWithTheTolerance).
  EXPECT_LT(e.relative_error, 1e-4);  // issue 7: closes to 1e-4 relative (the rtol 1e-6 run below: 1e-6)
  std::printf("[ WLTC kinetic ] metered %.4f kJ, from the states %.6f kJ, integration error %.2e\n", e.kinetic_change_J / 1e3,
              e.kinetic_change_states_J / 1e3, e.kinetic_integration_error);
  EXPECT_NEAR(e.kinetic_change_states_J, 0.0, 1.0);
  EXPECT_LT(e.kinetic_integration_error, 1e-3);
  EXPECT_GT(e.gearbox_loss_J, 0.0);
  EXPECT_GT(e.battery_regen_J, 0.0);
  EXPECT_GT(e.brake_front_J, 0.0);
  // Net battery = discharge - regeneration (the two meters split the same power).
  EXPECT_NEAR(e.battery_J, e.battery_discharge_J - e.battery_regen_J, 1e-6 * e.battery_discharge_J);
  // The wheel work covers the road load, the brakes and the kinetic energy of the body and wheels (the drive line
  // beyond the hubs is the gearbox, shafts and rotor): drive - return = road + brakes + slope + dKE(body, wheels).
  EXPECT_GT(e.wheel_drive_J, e.road_loss_J);
  // The balance itself, with the kinetic work the meters of the body and the four wheels give (the rotor's and the
  // gearbox shafts' lie beyond the hubs); the tyre slip power is drawn at the rear hubs too. It closes to the
  // balance's own tolerance, 1e-4 of the discharge (seen: 0.28 kJ = 1.5e-5, the residual above); leaving out
  // the slip (117 kJ) or the kinetic work (13.3 kJ) is 7e-4 of it or more.
  const Result& raw = wltc_run(GearboxVariant::Physical).raw;
  double dKE_body_wheels = 0.0;
  for (const char* body : {"body", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"})
    dKE_body_wheels += raw.final_value(fmt::format("vehicle.e_kinetic_{}.E", body));
  const double lhs = e.wheel_drive_J - e.wheel_brake_J;
  const double rhs = e.road_loss_J + e.brake_front_J + e.brake_rear_J + e.slope_J + e.tyre_slip_J + dKE_body_wheels;
  std::printf("[ WLTC wheel balance, kJ ] drive %.4f - return %.4f = %.4f; road %.4f + brakes %.4f + slope %.4f + slip %.4f + "
              "dKE %.4f = %.4f\n",
              e.wheel_drive_J / 1e3, e.wheel_brake_J / 1e3, lhs / 1e3, e.road_loss_J / 1e3, (e.brake_front_J + e.brake_rear_J) / 1e3,
              e.slope_J / 1e3, e.tyre_slip_J / 1e3, dKE_body_wheels / 1e3, rhs / 1e3);
  EXPECT_NEAR(lhs, rhs, 1e-4 * e.battery_discharge_J);
  EXPECT_GT(dKE_body_wheels, 0.9 * e.kinetic_change_J);  // the body carries nearly all the kinetic work
}

TEST(Erad2450Vehicle, KineticChangeOfATraceEndingAtSpeedIsHalfMeffVSquared) {
  // A user trace that does not end at rest: 0 -> 36 km/h in 10 s (1 s samples), then 5 s at 36 km/h, read from a
  // CSV as `edrive cycle --cycle FILE` reads it. The state-based change of kinetic energy is then, by hand,
  // 1/2 m_eff v_end^2 with m_eff = 2500 + 4 * 1.8 / 0.336^2 + 0.072 * 8.895^2 / 0.336^2 = 2614.2 kg (the map gearbox
  // has no inertia of its own; CoastDownFrom100KmhMatchesAHandIntegration) and v_end ~ 10 m/s:
  // 0.5 * 2614.2 * 10^2 = 130.71 kJ. The rear tyres' slip (~0.5 % of the wheel speed at ~1 kN) changes the wheel
  // and rotor terms by < 1e-3 of that.
  std::string csv = "time_s,speed_kmh\n";
  for (int t = 0; t <= 15; ++t) csv += fmt::format("{},{}\n", t, t <= 10 ? 3.6 * t : 36.0);
  const vehicle::DriveCycle c = vehicle::load_drive_cycle(write_temp("ramp_to_36.csv", csv), kModels);
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  Erad2450Vehicle car(spec(), c, o);
  const CycleResult r = car.simulate();
  const double v_end = r.raw.final_value(car.names().v);
  const double m_eff = 2614.2;
  EXPECT_NEAR(car.effective_mass_kg(), m_eff, 0.05);
  EXPECT_NEAR(v_end, 10.0, 0.1);
  EXPECT_NEAR(0.5 * m_eff * 10.0 * 10.0, 130.71e3, 1.0);
  const double dKE_hand = 0.5 * m_eff * v_end * v_end;
  std::printf("[ ramp to 36 km/h ] v_end %.4f m/s, dKE states %.2f J, metered %.2f J, hand %.2f J\n", v_end,
              r.energy.kinetic_change_states_J, r.energy.kinetic_change_J, dKE_hand);
  EXPECT_NEAR(r.energy.kinetic_change_states_J / dKE_hand, 1.0, 5e-4);  // seen: +8e-5
  EXPECT_NEAR(r.energy.kinetic_change_J / dKE_hand, 1.0, 1e-3);         // seen: +2e-4  // the metered work: within the integration error
  EXPECT_LT(r.energy.relative_error, 1e-4);
}

TEST(Erad2450Vehicle, WltcRegenerationRespectsEveryLimit) {
  const auto& r = wltc_run(GearboxVariant::Physical);
  const auto& n_m = r.trace("machine_speed_rpm");
  const auto& tau = r.trace("machine_torque_Nm");
  const auto& T_regen = r.trace("T_regen_wheel_Nm");
  const auto& T_dem = r.trace("T_brake_demand_wheel_Nm");
  const double i = 79.0 / 27.0 * 76.0 / 25.0;
  int regen_samples = 0;
  double max_regen_kW = 0.0;
  for (std::size_t s = 0; s < r.time_s.size(); ++s) {
    const double w = n_m[s] * std::numbers::pi / 30.0;
    const double env = std::min(626.0, 245e3 / std::max(std::abs(w), 1e-9));
    EXPECT_LE(std::abs(tau[s]), env * (1 + 1e-9) + 1e-9) << "machine envelope at t = " << r.time_s[s];
    EXPECT_LE(-tau[s] * w, 245e3 * (1 + 1e-9)) << "245 kW at t = " << r.time_s[s];
    // The traces are IDAS's interpolants at the output times: an algebraic torque is within the solver's torque
    // tolerance of its equation there (VehicleOptions::default_unit_tolerances(): 1e-3 N m). A released pedal's
    // demand may dip below 0 within the command tolerance (1e-3 of 8240 N m; the VCU does not clamp at 0).
    EXPECT_LE(T_regen[s], 0.3 * std::max(T_dem[s], 0.0) * (1 + 1e-12) + 1e-3) << "rear-axle share at t = " << r.time_s[s];
    EXPECT_GE(T_dem[s], -8.3) << "brake demand at t = " << r.time_s[s];
    EXPECT_LE(T_regen[s], i * env * (1 + 1e-9) + 1e-9) << "regeneration cap at t = " << r.time_s[s];
    if (-tau[s] * w > 0.0) {
      ++regen_samples;
      max_regen_kW = std::max(max_regen_kW, -tau[s] * w / 1e3);
    }
  }
  EXPECT_GT(regen_samples, 100);
  std::printf("[ WLTC regen ] %d samples regenerating, max %.1f kW\n", regen_samples, max_regen_kW);
}

TEST(Erad2450Vehicle, MapAndPhysicalGearboxWithinThreePercentOnTheWltc) {
  const auto& p = wltc_run(GearboxVariant::Physical);
  const auto& m = wltc_run(GearboxVariant::Map);
  std::printf("[ WLTC ] loss physical %.3f Wh, map %.3f Wh (%+.2f %%); oil max %.2f / %.2f C\n", p.loss_energy_Wh, m.loss_energy_Wh,
              100.0 * (m.loss_energy_Wh / p.loss_energy_Wh - 1.0), p.oil_temp_max_C, m.oil_temp_max_C);
  EXPECT_NEAR(m.loss_energy_Wh / p.loss_energy_Wh, 1.0, 0.03);
  EXPECT_LT(m.energy.relative_error, 1e-4);
  EXPECT_LT(m.speed_rms_error_kmh, 1.0);
  ASSERT_EQ(m.class_energy_Wh.size(), 1u);  // the map has one loss source, no class split
  // The physical gearbox's classes sum to the metered total (trapezoid of the 0.5 s traces vs the heat meter).
  double sum = 0.0;
  for (const auto& [cls, Wh] : p.class_energy_Wh) sum += Wh;
  EXPECT_NEAR(sum / p.loss_energy_Wh, 1.0, 0.01);
  for (const char* cls : {"mesh", "churning", "bearings", "seals"}) EXPECT_GT(p.class_share.at(cls), 0.0) << cls;
  EXPECT_NEAR(p.dwell.total_Wh("total") / sum, 1.0, 1e-9);
}

TEST(Erad2450Vehicle, CycleErrorsFallWithTheTolerance) {
  // The map-based WLTC at rtol 1e-6 (the reference) against the default run: the gearbox loss energy agrees to
  // < 3e-4, the kinetic integration error falls below 1e-4, and the balance closes to the library's 1e-6
  // standard (measured 3.5e-8; 4e-6 at the default rtol 1e-4).
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  o.solver.rtol = 1e-6;
  Erad2450Vehicle car(spec(), wltc(), o);
  const CycleResult ref = car.simulate();
  const CycleResult& def = wltc_run(GearboxVariant::Map);
  std::printf("[ WLTC map rtol 1e-6 ] %ld steps, wall %.3f s, loss %.4f Wh (default %.4f Wh, %+.2e), kinetic error %.2e (default %.2e), "
              "balance %.2e (default %.2e)\n",
              ref.stats.steps, ref.wall_s, ref.loss_energy_Wh, def.loss_energy_Wh, def.loss_energy_Wh / ref.loss_energy_Wh - 1.0,
              ref.energy.kinetic_integration_error, def.energy.kinetic_integration_error, ref.energy.relative_error,
              def.energy.relative_error);
  EXPECT_NEAR(def.loss_energy_Wh / ref.loss_energy_Wh, 1.0, 3e-4);
  EXPECT_LT(ref.energy.kinetic_integration_error, 1e-4);
  EXPECT_LT(ref.energy.kinetic_integration_error, def.energy.kinetic_integration_error);
  EXPECT_LT(ref.energy.relative_error, 1e-6);
}

TEST(Erad2450Vehicle, NedcRunsWithThePhysicalGearbox) {
  // The NEDC's sharp corners (constant-acceleration ramps, 1 Hz samples) used to stop the run at a brake onset.
  Erad2450Vehicle car(spec(), vehicle::load_drive_cycle("nedc", kModels), VehicleOptions{});
  const CycleResult r = car.simulate();
  std::printf("[ NEDC physical ] %ld steps, wall %.3f s, loss %.2f Wh, RMS error %.3f km/h\n", r.stats.steps, r.wall_s,
              r.loss_energy_Wh, r.speed_rms_error_kmh);
  EXPECT_NEAR(r.distance_km / 11.028, 1.0, 0.005);
  EXPECT_LT(r.speed_rms_error_kmh, 1.0);
  EXPECT_LT(r.energy.relative_error, 1e-4);
  EXPECT_LT(r.energy.kinetic_integration_error, 1e-3);
}

// 60 s at rest, an 18 s trip 0 -> 20 -> 0 km/h (1 s samples), 52 s at rest: 50.0 m by hand (trapezoids of the
// samples: 0.5 * 18 s * 20 / 3.6 m/s).
vehicle::DriveCycle short_trip() {
  vehicle::DriveCycle c;
  c.name = "short trip";
  for (int t = 0; t <= 130; ++t) {
    c.time_s.push_back(t);
    c.speed_kmh.push_back(t <= 60 || t >= 78 ? 0.0 : (t <= 69 ? 20.0 * (t - 60) / 9.0 : 20.0 * (78 - t) / 9.0));
  }
  return c;
}

TEST(Erad2450Vehicle, ShortTripBetweenLongStopsIsDriven) {
  // Without the step cap at the trace's 1 s sample interval IDAS's steps grew to ~24 s at rest and could step over
  // the whole trip (start and end at rest): the car then never drove it (seen on the WLTC at 512-530 s).
  const vehicle::DriveCycle c = short_trip();
  EXPECT_DOUBLE_EQ(c.min_sample_interval_s(), 1.0);
  EXPECT_NEAR(c.distance_km(), 0.05, 1e-12);
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  Erad2450Vehicle car(spec(), c, o);
  const CycleResult r = car.simulate();
  EXPECT_NEAR(r.distance_km * 1000.0, 50.0, 0.5);
  EXPECT_LT(r.speed_max_error_kmh, 1.0);
  EXPECT_LT(r.energy.relative_error, 1e-4);
}

TEST(Erad2450Vehicle, PartsKeepTheNamesAndMeterEveryStoringBody) {
  // The vehicle is assembled from its parts (models/vehicle/) into the model's own scope: the names the results,
  // the tolerances and --set use stay "vehicle.<component>". A kinetic work meter sits on every component that
  // reports kinetic energy storage: body, 4 wheels, rotor and the physical gearbox's shafts.
  Erad2450Vehicle car(spec(), short_trip(), VehicleOptions{});
  int storing = 0;
  for (const auto& c : car.model().components()) storing += c->kinetic_energy_storage() ? 1 : 0;
  const auto& meters = car.names().meters.kinetic;
  EXPECT_EQ(static_cast<int>(meters.size()), storing);
  EXPECT_GT(storing, 6);  // + the gearbox shafts
  std::vector<std::string> works;
  for (const auto& k : meters) works.push_back(k.work);
  EXPECT_EQ(works.front().rfind("vehicle.e_kinetic_gearbox_shaft_", 0), 0u) << works.front();  // the gearbox comes first
  for (const char* body : {"body", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr", "rotor"})
    EXPECT_NE(std::find(works.begin(), works.end(), fmt::format("vehicle.e_kinetic_{}.E", body)), works.end()) << body;
  // The tolerances by name, taken from the components built, are the documented ones (docs/vehicle.md).
  std::map<std::string, double> expected;
  for (const char* n : {"vehicle.side_shaft_l.phi", "vehicle.side_shaft_r.phi"}) expected[n] = 1e-4;
  for (const char* n : {"vehicle.driver.A", "vehicle.driver.B", "vehicle.driver.x_i", "vehicle.driver.accelerate", "vehicle.driver.brake",
                        "vehicle.brake_fl.z", "vehicle.brake_fr.z", "vehicle.brake_rl.z", "vehicle.brake_rr.z"})
    expected[n] = 1e-3;
  expected["vehicle.machine.tau_lag"] = 0.313;
  for (const char* n : {"vehicle.brake_front_power.y", "vehicle.brake_rear_power.y", "vehicle.side_shaft_damping.y", "vehicle.hub_power.y",
                        "vehicle.tyre_slip_power.y"})
    expected[n] = 0.1;
  EXPECT_EQ(car.default_absolute_tolerances(), expected);
  EXPECT_EQ(car.names().v, "vehicle.body.v");
  EXPECT_EQ(car.names().wheel_F[2], "vehicle.wheel_rl.F_x");
  EXPECT_EQ(car.names().machine_speed, "vehicle.rotor.flange_a.w");
}

TEST(Erad2450Vehicle, OneAbsoluteToleranceForAllReplacesTheDefaults) {
  // `edrive cycle --atol`: with apply_default_absolute_tolerances = false every unknown uses atol x nominal. At the
  // default atol 1e-8 that is the tight setting the per-name and per-unit defaults relax (docs/vehicle.md "Solver
  // settings"), so the same trip takes more steps and drives the same distance.
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  Erad2450Vehicle relaxed(spec(), short_trip(), o);
  const CycleResult r0 = relaxed.simulate();
  o.apply_default_absolute_tolerances = false;
  Erad2450Vehicle tight(spec(), short_trip(), o);
  const CycleResult r1 = tight.simulate();
  std::printf("[ short trip ] steps %ld with the default tolerances, %ld with atol 1e-8 x nominal for all\n", r0.stats.steps,
              r1.stats.steps);
  EXPECT_GT(r1.stats.steps, r0.stats.steps * 5 / 4);
  EXPECT_NEAR(r1.distance_km * 1000.0, 50.0, 0.5);  // the hand value of short_trip()
  EXPECT_NEAR(r1.distance_km, r0.distance_km, 0.002 * r0.distance_km);
}

// --- road load and coast-down --------------------------------------------------------------------------------------

TEST(Erad2450Vehicle, CruiseTractiveForceEqualsRoadLoadByHand) {
  // 80 km/h on a 3 % slope, settled (120 s). By hand (erad2450.md data): v = 22.222 m/s,
  // f_R = 0.007 + 0.002 * 0.8 = 0.0086, cos a = 1/sqrt(1.0009), sin a = 0.03/sqrt(1.0009);
  // F_roll = 0.0086 * 2500 * 9.81 cos a = 210.81 N, F_aero = 0.5 * 1.18 * 0.35 * 2.65 * 22.222^2 = 270.24 N,
  // F_slope = 2500 * 9.81 sin a = 735.42 N; total 1216.47 N.
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  o.output_interval_s = 1.0;
  Erad2450Vehicle car(spec(), vehicle::constant_speed_cycle(80.0, 120.0, 3.0), o);
  const auto r = car.simulate();
  const double v = 80.0 / 3.6, sec = std::sqrt(1.0 + 0.03 * 0.03);
  const double F_roll = (0.007 + 0.002 * 0.8) * 2500 * 9.81 / sec;
  const double F_aero = 0.5 * 1.18 * 0.35 * 2.65 * v * v;
  const double F_slope = 2500 * 9.81 * 0.03 / sec;
  const double F_hand = F_roll + F_aero + F_slope;
  EXPECT_NEAR(F_hand, 1216.47, 0.01);
  const auto& raw = r.raw;
  double F_tyres = 0.0;
  for (int k = 0; k < 4; ++k) F_tyres += car.names().wheel_F_sign[k] * raw.final_value(car.names().wheel_F[k]);
  const double hub_power = raw.final_value(car.names().hub_power_l) + raw.final_value(car.names().hub_power_r);
  std::printf("[ cruise ] v %.4f m/s, tractive %.3f N (hand %.3f N), hub power / v %.3f N\n", raw.final_value(car.names().v), F_tyres,
              F_hand, hub_power / v);
  EXPECT_NEAR(raw.final_value(car.names().v), v, 0.01);
  EXPECT_NEAR(raw.final_value(car.names().F_roll), F_roll, 1e-3 * F_roll);
  EXPECT_NEAR(raw.final_value(car.names().F_aero), F_aero, 2e-3 * F_aero);
  EXPECT_NEAR(raw.final_value(car.names().F_slope), F_slope, 1e-9 * F_slope);
  EXPECT_NEAR(F_tyres / F_hand, 1.0, 2e-3);
  // Hub power / v also carries the rear tyres' slip power: slip s = F / (mu F_z B C) = 608 / (6131 * 19) = 0.52 %.
  EXPECT_NEAR(hub_power / v / F_hand, 1.0 + 0.0052, 1e-3);  // the rear hubs deliver it (the front wheels roll free)
}

TEST(Erad2450Vehicle, CoastDownFrom100KmhMatchesAHandIntegration) {
  // Machine off, no brakes, from 100 km/h for 30 s. Hand: m_eff dv/dt = -(F_roll(v) + F_aero(v)) - P_gb(t)/v with
  // m_eff = 2500 + 4 * 1.8 / 0.336^2 + 0.072 * 8.895^2 / 0.336^2 = 2614.2 kg (the map gearbox has no inertia of its
  // own) and P_gb the gearbox drag, integrated by RK4 at 0.01 s. P_gb is not taken from the run: it is the physical
  // bench model (GearboxBench, the model the map is generated from) at no load (the machine is off: the input
  // torque is 0, the output carries only the drag torque, ~7 N m, whose mesh loss is < 1 W) and the oil temperature
  // of the run, solved at 5 speeds over 80..100 km/h and interpolated linearly in v.
  VehicleOptions o;
  o.gearbox = GearboxVariant::Map;
  o.loss_table = loss_table();
  o.machine_off = true;
  o.v_start_kmh = 100.0;
  o.output_interval_s = 0.5;
  vehicle::DriveCycle c = vehicle::constant_speed_cycle(100.0, 30.0);
  Erad2450Vehicle car(spec(), c, o);
  const double i = car.ratio();
  const double m_eff = 2500 + 4 * 1.8 / (0.336 * 0.336) + 0.072 * i * i / (0.336 * 0.336);
  EXPECT_NEAR(car.effective_mass_kg() / m_eff, 1.0, 1e-12);
  const auto r = car.simulate();
  const auto& T_oil = r.trace("T_oil_C");
  const double T_oil_mean = 0.5 * (T_oil.front() + T_oil.back());
  EXPECT_LT(T_oil.back() - T_oil.front(), 2.0);  // one oil temperature for the whole run
  gearbox::GearboxBench bench(spec());
  std::vector<double> v_grid, P_grid;
  for (const double v_kmh : {80.0, 85.0, 90.0, 95.0, 100.0}) {
    const double n_out = v_kmh / 3.6 / 0.336 * 30.0 / std::numbers::pi;  // 100 km/h: 789.6 rpm
    v_grid.push_back(v_kmh / 3.6);
    P_grid.push_back(bench.solve({0.0, n_out, T_oil_mean, analysis::PowerFlow::Motor}).loss_W);
  }
  const Table1D P_gb("gearbox drag", {v_grid}, P_grid, Interpolation::Linear, Extrapolation::Linear);
  // The run's drag (the map's loss) against the bench at the start (100 km/h) and the end speed.
  const auto& drag = r.trace("loss_total_W");
  const double P_end = P_gb(r.trace("v_kmh").back() / 3.6);
  std::printf("[ coast-down ] oil %.2f..%.2f C; drag at 100 km/h: run %.1f W, bench %.1f W; at the end: run %.1f W, bench %.1f W\n",
              T_oil.front(), T_oil.back(), drag.front(), P_grid.back(), drag.back(), P_end);
  // The map interpolates linearly between its nodes (20/40 degC, 532/900 rpm, 0/-40 N m) a loss that is convex in
  // temperature and speed, so it lies above the bench in between (seen: +6.5 % at the start, 25 degC, 790 rpm).
  EXPECT_GT(drag.front() / P_gb(100 / 3.6), 1.0);
  EXPECT_LT(drag.front() / P_gb(100 / 3.6), 1.08);
  EXPECT_NEAR(drag.back() / P_end, 1.0, 0.08);
  auto dvdt = [&](double, double v) {
    const double f_R = 0.007 + 0.002 * v / (100 / 3.6);
    return -(f_R * 2500 * 9.81 + 0.5 * 1.18 * 0.35 * 2.65 * v * v + P_gb(v) / v) / m_eff;
  };
  double v = 100 / 3.6, t = 0.0;
  const double h = 0.01;
  const auto& v_sim = r.trace("v_kmh");
  double max_dev = 0.0;
  std::size_t s = 1;
  while (s < r.time_s.size()) {
    const double k1 = dvdt(t, v), k2 = dvdt(t + h / 2, v + h / 2 * k1), k3 = dvdt(t + h / 2, v + h / 2 * k2), k4 = dvdt(t + h, v + h * k3);
    v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
    if (std::abs(t - r.time_s[s]) < 1e-6) {
      max_dev = std::max(max_dev, std::abs(v * 3.6 - v_sim[s]));
      ++s;
    }
  }
  std::printf("[ coast-down ] 100 -> %.3f km/h in 30 s (hand %.3f km/h), max |dev| %.4f km/h; gearbox drag %.0f..%.0f W\n",
              v_sim.back(), v * 3.6, max_dev, r.trace("loss_total_W").front(), r.trace("loss_total_W").back());
  EXPECT_LT(max_dev, 0.05);
  EXPECT_LT(v_sim.back(), 95.0);  // it does slow down: ~0.2 m/s2 at 100 km/h
  EXPECT_NEAR(r.energy.brake_front_J + r.energy.brake_rear_J, 0.0, 1e-6);
  EXPECT_NEAR(r.energy.battery_J, 0.0, 1e-6);
  EXPECT_LT(r.energy.relative_error, 1e-4);
}

// --- the command ---------------------------------------------------------------------------------------------------

TEST(CycleCommand, NedcWithTheMapGearboxWritesJsonTracesAndClassification) {
  const auto dir = std::filesystem::temp_directory_path() / "edrive_cycle_cli";
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "nedc.json").string(), csv = (dir / "nedc.csv").string(), cls = (dir / "cls.csv").string();
  const std::string cmd = fmt::format("'{}' cycle --cycle nedc --gearbox map --json '{}' --out '{}' --classification '{}' --quiet > '{}' 2>&1",
                                      EDRIVE_CLI, json, csv, cls, (dir / "out.txt").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  for (const char* key : {"distance_km", "speed_rms_error_kmh", "loss_energy_Wh", "shares", "mean_abs_output_torque_Nm",
                          "mean_output_speed_rpm", "oil_temp_max_C", "wall_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["distance_km"].get<double>() / 11.028, 1.0, 0.005);
  EXPECT_LT(j["speed_rms_error_kmh"].get<double>(), 1.0);
  EXPECT_TRUE(j["shares"]["mesh"].is_null());  // the map has no class split
  EXPECT_NEAR(j["shares"]["map"].get<double>(), 1.0, 1e-12);
  std::ifstream t(csv);
  std::string header;
  std::getline(t, header);
  EXPECT_NE(header.find("time_s,v_ref_kmh,v_kmh"), std::string::npos);
  EXPECT_NE(header.find("loss_map_W"), std::string::npos);
  // The map stays inside its grid on the NEDC; the assembly's structural probe (random states) used to leave a
  // false "evaluated outside its grid" warning at T = -57 degC.
  std::ifstream o((dir / "out.txt").string());
  const std::string text((std::istreambuf_iterator<char>(o)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("outside its grid"), std::string::npos) << text;
}

TEST(CycleCommand, UserTraceWithThePhysicalGearboxDrawsTheClassificationPerLossClass) {
  // A 60 s user trace: 0 -> 50 km/h in 20 s, 20 s cruise, braked to rest in 15 s, 5 s standing. The pictures
  // include the classification heat maps of the total and of every loss class, drive and coast (the data and
  // gnuplot scripts are written even where gnuplot is missing).
  std::string trace = "time_s,speed_kmh\n";
  for (int t = 0; t <= 60; ++t) {
    const double v = t <= 20 ? 2.5 * t : (t <= 40 ? 50.0 : (t <= 55 ? 50.0 - 50.0 * (t - 40) / 15.0 : 0.0));
    trace += fmt::format("{},{}\n", t, v);
  }
  const auto path = write_temp("user_trace.csv", trace);
  const auto dir = std::filesystem::temp_directory_path() / "edrive_cycle_plots";
  std::filesystem::remove_all(dir);
  const std::string json = (dir / "run.json").string();
  std::filesystem::create_directories(dir);
  const std::string cmd = fmt::format("'{}' cycle --cycle '{}' --json '{}' --plots '{}' --quiet > '{}' 2>&1", EDRIVE_CLI, path, json,
                                      dir.string(), (dir / "out.txt").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  // 0.5 (20 s at mean 25 km/h) + 20 s x 50 + 15 s x 25 (trapezoids over 1 s samples) = 138.89 + 277.78 + 104.17 m.
  EXPECT_NEAR(j["distance_km"].get<double>(), 0.52083, 0.005 * 0.52083);
  EXPECT_LT(j["energy_J"]["relative_error"].get<double>(), 1e-4);  // issue 7: closes to 1e-4 relative
  for (const char* cls : {"mesh", "bearings", "seals", "churning"})
    for (const char* mode : {"drive", "coast"}) {
      const auto f = dir / fmt::format("cycle_classification_{}_{}.dat", cls, mode);
      EXPECT_TRUE(std::filesystem::exists(f)) << f;
    }
  EXPECT_TRUE(std::filesystem::exists(dir / "cycle_classification_drive.dat"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cycle_classification_effects_drive.dat"));  // no energy: no picture
}

TEST(CycleCommand, BadCycleFileFailsWithFileAndLine) {
  const auto bad = write_temp("cli_bad.csv", "time_s,speed_kmh\n0,0\n1,5\n1,6\n");
  const auto out = (std::filesystem::temp_directory_path() / "edrive_cycle_cli_bad.txt").string();
  const int rc = std::system(fmt::format("'{}' cycle --cycle '{}' > '{}' 2>&1", EDRIVE_CLI, bad, out).c_str());
  // An error exit 1..127, not success and not a crash (a signal: WIFSIGNALED, or 128 + signal through the shell).
  ASSERT_TRUE(WIFEXITED(rc)) << rc;
  EXPECT_GE(WEXITSTATUS(rc), 1);
  EXPECT_LE(WEXITSTATUS(rc), 127);
  std::ifstream f(out);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(bad + ":4:"), std::string::npos) << text;
}

}  // namespace
}  // namespace edrive::erad2450
