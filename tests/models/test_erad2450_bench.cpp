// The eRAD2450 on its test bench, built from the bundled data file: kinematics, power balance at every map point,
// physical sanity, and a regression of the 40 degC motor map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "lib/units.h"
#include "models/analysis/map_grid.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive {
namespace {

using analysis::MapPoint;
using analysis::OperatingPoint;
using analysis::PowerFlow;

const std::string kModel = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json";

class Erad2450Bench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new gearbox::GearboxSpec(gearbox::read_gearbox_spec(kModel));
    bench_ = new gearbox::GearboxBench(*spec_);
    points_ = new std::vector<MapPoint>(bench_->solve_all(analysis::MapGrid{}.points()));
  }
  static void TearDownTestSuite() {
    delete points_;
    delete bench_;
    delete spec_;
  }
  static const MapPoint& at(double T, double n, double temp, PowerFlow mode) {
    for (const auto& p : *points_)
      if (p.op.output_torque_Nm == T && p.op.output_speed_rpm == n && p.op.oil_temp_C == temp && p.op.mode == mode) return p;
    throw std::runtime_error("no such map point");
  }
  static double sum_of(const MapPoint& p, const std::string& prefix) {
    double s = 0.0;
    for (const auto& [col, w] : p.breakdown)
      if (col.rfind(prefix, 0) == 0) s += w;
    return s;
  }
  static gearbox::GearboxSpec* spec_;
  static gearbox::GearboxBench* bench_;
  static std::vector<MapPoint>* points_;
};
gearbox::GearboxSpec* Erad2450Bench::spec_ = nullptr;
gearbox::GearboxBench* Erad2450Bench::bench_ = nullptr;
std::vector<MapPoint>* Erad2450Bench::points_ = nullptr;

TEST_F(Erad2450Bench, DefaultGridHas136Points) {
  // 7 torques x 5 speeds - (2700 N m, 900 rpm) = 34 points, x 2 temperatures x 2 modes.
  EXPECT_EQ(points_->size(), 136u);
  for (const auto& p : *points_) EXPECT_FALSE(p.used_transient_fallback);
}

TEST_F(Erad2450Bench, KinematicsAndTorqueBalance) {
  // Overall ratio (79/27)(76/25) = 8.894815 (physics.md 3.2).
  const double i = (79.0 / 27.0) * (76.0 / 25.0);
  EXPECT_NEAR(bench_->ratio(), i, 1e-12);
  for (const auto& p : *points_) {
    EXPECT_NEAR(p.input_speed_rpm, i * p.op.output_speed_rpm, 1e-8 * p.input_speed_rpm);
    // Input torque = output torque / ratio + loss torque (motor), - loss torque (generator), at the input speed.
    const double w_in = units::rpm_to_rad_s(p.input_speed_rpm);
    const double sign = p.op.mode == PowerFlow::Motor ? 1.0 : -1.0;
    EXPECT_NEAR(p.input_torque_Nm, p.op.output_torque_Nm / i + sign * p.loss_W / w_in, 1e-9 * p.input_torque_Nm);
  }
  // Every shaft speed from the ratios: intermediate = input / (79/27), output = intermediate / (76/25).
  bench_->solve({367, 532, 40, PowerFlow::Motor});
  const auto& m = bench_->model();
  const auto& y = bench_->last_state();
  auto speed = [&](const std::string& port) {
    const auto [col, f] = m.across(port);
    return f * y[static_cast<std::size_t>(col)];
  };
  const double w_out = units::rpm_to_rad_s(532);
  EXPECT_NEAR(speed("bench.gearbox.shaft_output.flange_a.w"), w_out, 1e-9 * w_out);
  EXPECT_NEAR(speed("bench.gearbox.shaft_intermediate.flange_a.w"), w_out * 76.0 / 25.0, 1e-9 * w_out);
  EXPECT_NEAR(speed("bench.gearbox.shaft_input.flange_a.w"), w_out * i, 1e-9 * w_out);
  EXPECT_NEAR(speed("bench.gearbox.shaft_rotor.flange_a.w"), w_out * i, 1e-9 * w_out);
  EXPECT_NEAR(speed("bench.gearbox.shaft_drive.flange_a.w"), w_out, 1e-9 * w_out);
}

TEST_F(Erad2450Bench, PowerBalanceAtEveryPoint) {
  // Input - output power = sum of the component heat flows = heat into the oil node, to 1e-6 relative.
  for (const auto& op : analysis::MapGrid{}.points()) {
    const MapPoint p = bench_->solve(op);
    double sum = 0.0;
    for (const auto& [col, w] : p.breakdown) {
      EXPECT_GE(w, 0.0) << col;
      sum += w;
    }
    EXPECT_NEAR(sum / p.loss_W, 1.0, 1e-6) << op.output_torque_Nm << " N m " << op.output_speed_rpm << " rpm";
    EXPECT_NEAR(bench_->last_heat_to_oil_W() / p.loss_W, 1.0, 1e-6);
  }
}

TEST_F(Erad2450Bench, LossesGrowWithSpeedAndTorque) {
  // Every loss class grows with speed (viscous drag, sliding speed, seal torque x speed) and the load-dependent
  // ones with torque, so the total must grow along every row and column of the map.
  const std::vector<double> T{50, 97, 189, 367, 714, 1388, 2700}, n{110, 186, 315, 532, 900};
  for (double temp : {40.0, 80.0})
    for (PowerFlow mode : {PowerFlow::Motor, PowerFlow::Generator})
      for (std::size_t a = 0; a < T.size(); ++a)
        for (std::size_t b = 0; b < n.size(); ++b) {
          if (T[a] == 2700 && n[b] == 900) continue;
          const double P = at(T[a], n[b], temp, mode).loss_W;
          if (b + 1 < n.size() && !(T[a] == 2700 && n[b + 1] == 900)) {
            EXPECT_LT(P, at(T[a], n[b + 1], temp, mode).loss_W);
          }
          if (a + 1 < T.size() && !(T[a + 1] == 2700 && n[b] == 900)) {
            EXPECT_LT(P, at(T[a + 1], n[b], temp, mode).loss_W);
          }
        }
}

TEST_F(Erad2450Bench, NoLoadLossesAreLowerWhenTheOilIsWarm) {
  // Bearing drag M0 ~ (nu n)^(2/3) and churning fall with viscosity (nu 32 -> 9.655 mm2/s from 40 to 80 degC);
  // at the lowest torque the total loss must be lower at 80 degC at every speed.
  for (double n : {110.0, 186.0, 315.0, 532.0, 900.0}) {
    const MapPoint& cold = at(50, n, 40, PowerFlow::Motor);
    const MapPoint& warm = at(50, n, 80, PowerFlow::Motor);
    EXPECT_LT(warm.loss_W, cold.loss_W) << n << " rpm";
    EXPECT_LT(sum_of(warm, "loss_bearing_"), sum_of(cold, "loss_bearing_"));
    EXPECT_LT(sum_of(warm, "loss_churning"), sum_of(cold, "loss_churning"));
  }
}

TEST_F(Erad2450Bench, GeneratorLossesOfTheSameOrderAsMotor) {
  // Coast mode swaps driving and driven gears; the tooth load is the same torque, so the losses differ only by the
  // small change in transmitted torque: within a factor 0.8..1.25 at every point.
  for (const auto& p : *points_) {
    if (p.op.mode != PowerFlow::Generator) continue;
    const double motor = at(p.op.output_torque_Nm, p.op.output_speed_rpm, p.op.oil_temp_C, PowerFlow::Motor).loss_W;
    EXPECT_GT(p.loss_W / motor, 0.8);
    EXPECT_LT(p.loss_W / motor, 1.25);
  }
}

TEST_F(Erad2450Bench, NoLoadBearingAndSealLossesMatchPhysicsSheet) {
  // physics.md 7.3 / 8 at 8000 rpm input (899.40 rpm output): bearings M0 801.4 W, seals 182.08 W. At 900 rpm output
  // the input turns at 900 x 8.894815 = 8005.33 rpm: P0 ~ n^(5/3) -> x (8005.33/8000)^(5/3) = 1.001111, seals ~ n ->
  // x 1.000667. At 50 N m the load terms M1 add a little (bounded here by 3 %).
  const MapPoint& p = at(50, 900, 40, PowerFlow::Motor);
  EXPECT_NEAR(sum_of(p, "loss_seal_"), 182.08 * 1.000667, 0.05);
  const double bearings = sum_of(p, "loss_bearing_");
  EXPECT_GT(bearings, 801.4 * 1.001111 - 0.5);
  EXPECT_LT(bearings, 801.4 * 1.001111 * 1.03);
}

// Independent anchors per loss class at two operating points: input 8000 rpm (output 8000 / 8.894815 = 899.40 rpm),
// output 889.4815 N m (= 100 N m x 8.894815, so the stage-1 pinion carries ~100 N m as in physics.md 4.3), oil
// 40 degC (A) and 80 degC (B). Hand values from ../shared/docs/physics.md with the data of erad2450.json.
//  Seals (physics.md 8, P = 7.69e-6 d^2 n, no temperature law): 88.835 + 71.117 + 11.066 + 11.066 = 182.08 W, A and B.
//  Mesh (physics.md 4.3 test vector, Niemann, R_a 0.5 um, K_A = X_L = 1 as in the data file, rigid sharing = Ohlendorf
//  for eps_1, eps_2 <= 1): 539.65 W (stage 1, 100 N m) and 639.18 W (stage 2, 292.593 N m) at 40 degC. P = P_in mu H_V
//  with mu ~ (F_bt / b)^0.2 eta^-0.05, so P ~ T^1.2 eta^-0.05 at a fixed speed. The transmitted torque is the output
//  torque carried back through the drag of each shaft (the losses of B31, B32, B33, S31, S32 and churning on the
//  output shaft, B21, B22 on the intermediate one, taken from this point's breakdown: ~1 % corrections):
//   A: stage 2 (889.48 + 117.78 W / 94.185 rad/s) / 3.04 = 293.00 N m: 639.18 x (293.00 / 292.593)^1.2 = 640.25 W;
//      stage 1 (293.00 + 640.6 W / 286.32 rad/s + 259.7 W / 286.32) / 2.925926 = 101.21 N m: 539.65 x 1.01459 = 547.52 W.
//   B: eta80 = nu80 rho80 = 9.655 x 0.79805 = 7.705 mPa s (physics.md 2.1, 7.3; rho = 852 (1 - 0.0009742 x 65)),
//      (7.705 / 26.6)^-0.05 = 1.0639; stage 2 (889.48 + 87.33 / 94.185) / 3.04 = 292.90 N m: 639.18 x 1.0639 x 1.00125
//      = 680.89 W; stage 1 (292.90 + 681.7 / 286.32 + 153.2 / 286.32) / 2.925926 = 101.10 N m: 539.65 x 1.0639 x 1.01321
//      = 581.72 W.
//  Bearings (physics.md 7.3, Schaeffler M_0): the grease bearings carry no load term here, so B01 = B02 = 147.83 W
//  and B33 = 2.82 W at 40 degC, 52.76 / 52.76 / 1.01 W at 80 degC; the class is at least the M_0 sum, 801.4 W
//  (40 degC) and 332.8 W (80 degC), and at 50 N m (M_1 small) within 3 % above it.
//  Churning: no hand value yet (the sheet's Changenet regimes, physics.md 6.3, give 24.8 W (Re_c < 6000 form) or
//  282 W (Re_c > 9000 form) at A, Re_c = 15 700; the component blends them its own way): only its bounds.
TEST_F(Erad2450Bench, LossClassesAgainstHandValuesAtTwoOperatingPoints) {
  const double n_out = 8000.0 / 8.894815, T_out = 889.4815;
  struct Case {
    double oil_C, mesh1, mesh2, grease_input, b33, m0_sum;
  };
  for (const Case& c : {Case{40.0, 547.52, 640.25, 147.83, 2.82, 801.4}, Case{80.0, 581.72, 680.89, 52.76, 1.01, 332.8}}) {
    const MapPoint p = bench_->solve({T_out, n_out, c.oil_C, PowerFlow::Motor});
    const MapPoint p50 = bench_->solve({50.0, n_out, c.oil_C, PowerFlow::Motor});
    std::printf("[ hand anchors, %g degC ] mesh %.2f / %.2f W (hand %.2f / %.2f), seals %.3f W (182.08), bearings %.2f W "
                "(M_0 %.1f; at 50 N m %.2f), churning %.2f W\n",
                c.oil_C, sum_of(p, "loss_mesh_stage1"), sum_of(p, "loss_mesh_stage2"), c.mesh1, c.mesh2, sum_of(p, "loss_seal_"),
                sum_of(p, "loss_bearing_"), c.m0_sum, sum_of(p50, "loss_bearing_"), sum_of(p, "loss_churning"));
    EXPECT_NEAR(sum_of(p, "loss_mesh_stage1") / c.mesh1, 1.0, 3e-3) << c.oil_C;
    EXPECT_NEAR(sum_of(p, "loss_mesh_stage2") / c.mesh2, 1.0, 3e-3) << c.oil_C;
    EXPECT_NEAR(sum_of(p, "loss_seal_"), 182.08, 0.02) << c.oil_C;
    EXPECT_NEAR(sum_of(p, "loss_bearing_B01"), c.grease_input, 0.01) << c.oil_C;
    EXPECT_NEAR(sum_of(p, "loss_bearing_B02"), c.grease_input, 0.01) << c.oil_C;
    EXPECT_NEAR(sum_of(p, "loss_bearing_B33"), c.b33, 0.01) << c.oil_C;
    EXPECT_GT(sum_of(p, "loss_bearing_"), c.m0_sum) << c.oil_C;
    EXPECT_GT(sum_of(p50, "loss_bearing_"), c.m0_sum - 0.1) << c.oil_C;
    EXPECT_LT(sum_of(p50, "loss_bearing_"), 1.03 * c.m0_sum) << c.oil_C;
    EXPECT_GT(sum_of(p, "loss_churning"), 0.0) << c.oil_C;
    EXPECT_LT(sum_of(p, "loss_churning"), 282.0) << c.oil_C;
  }
}

TEST_F(Erad2450Bench, RegressionOfThe40CMotorMap) {
  // A change detector, not a check of the physics (LossClassesAgainstHandValuesAtTwoOperatingPoints is that): values
  // recorded from this model after checking them against the sanity tests above (2026-12-12). The model is
  // deterministic; the tolerance 0.05 % covers solver tolerance (Newton converges to 1e-10) and platform rounding,
  // and any change of physics or data beyond it must be a deliberate update of these numbers.
  const std::map<std::pair<double, double>, double> expected{
      {{50, 110}, 55.9030},    {{50, 900}, 1057.9854},  {{367, 315}, 410.4977},  {{714, 532}, 1138.1624},
      {{1388, 900}, 3344.8704}, {{2700, 110}, 977.4656}, {{2700, 532}, 3824.1056}};
  for (const auto& [k, P] : expected) EXPECT_NEAR(at(k.first, k.second, 40, PowerFlow::Motor).loss_W / P, 1.0, 5e-4) << k.first << " N m " << k.second << " rpm";
}

}  // namespace
}  // namespace edrive
