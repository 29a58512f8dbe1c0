// Measured rows against the gearbox's rating (refused, or warned with --allow-outside-rating) and, without a
// rating, against the envelope its data implies (warned); rows that cannot be measurements are always refused.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/error.h"
#include "models/analysis/measurement_envelope.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/models/edited_data_file.h"
#include "tests/test_support.h"

namespace edrive::analysis {
namespace {

using test::expect_error;

const std::string kHeader = "output_torque_Nm,output_speed_rpm,oil_temp_C,loss_W\n";

gearbox::GearboxSpec shipped() { return gearbox::read_gearbox_spec(test::shipped_erad2450()); }

gearbox::GearboxSpec without_rating() {
  return gearbox::read_gearbox_spec(test::edited_erad2450("env_norating.json", [](nlohmann::json& j) { j.erase("rating"); }));
}

MeasuredMap map_of(const std::string& name, const std::string& rows) { return read_measured_map(test::write_temp_text(name, kHeader + rows)); }

// The eRAD2450's overall ratio (79/27)(76/25) = 8.894815.
constexpr double kRatio = 79.0 / 27.0 * 76.0 / 25.0;

TEST(MeasurementEnvelope, RatingReferredToTheOutput) {
  const Envelope e = envelope_of(shipped());
  EXPECT_TRUE(e.rated);
  EXPECT_NEAR(*e.max_output_torque_Nm, 626.0 * kRatio, 1e-9);  // 5568.15 N m
  EXPECT_NEAR(*e.max_output_speed_rpm, 16500.0 / kRatio, 1e-9);  // 1855.0 rpm
  EXPECT_EQ(e.oil_temp_C->first, 0.0);
  EXPECT_EQ(e.oil_temp_C->second, 120.0);
}

TEST(MeasurementEnvelope, TheShippedMeasurementIsInsideTheRating) {
  const auto m = read_measured_map(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/measured_loss_40C.csv");
  EXPECT_TRUE(check_envelope(m, shipped(), false).empty());
}

TEST(MeasurementEnvelope, TorqueAboveTheRatingIsRefusedWithFileLineFieldAndLimit) {
  const auto m = map_of("env_t.csv", "50,110,40,58\n1e12,500,40,900\n");
  expect_error<InputError>([&] { check_envelope(m, shipped(), false); },
                           {m.source + ":3: output_torque_Nm = 1e+12 N m is above the rated 5568.15 N m",
                            "rating/max_input_torque_Nm = 626 N m", "--allow-outside-rating"});
}

TEST(MeasurementEnvelope, SpeedAndTemperatureOutsideTheRatingAreRefused) {
  const auto fast = map_of("env_n.csv", "50,2000,40,500\n");
  expect_error<InputError>([&] { check_envelope(fast, shipped(), false); },
                           {fast.source + ":2: output_speed_rpm = 2000 rpm is above the rated 1855.01 rpm", "rating/max_input_speed_rpm = 16500 rpm"});
  const auto cold = map_of("env_cold.csv", "50,500,-10,500\n");
  expect_error<InputError>([&] { check_envelope(cold, shipped(), false); },
                           {cold.source + ":2: oil_temp_C = -10 degC is below the rated 0 degC", "rating/oil_temp_C = [0, 120] degC"});
  const auto hot = map_of("env_hot.csv", "50,500,130,500\n");
  expect_error<InputError>([&] { check_envelope(hot, shipped(), false); }, {hot.source + ":2: oil_temp_C = 130 degC is above the rated 120 degC"});
}

TEST(MeasurementEnvelope, AllowedRowsOutsideTheRatingGiveOneWarningPerProblemWithTheRowCount) {
  const auto m = map_of("env_allow.csv", "6000,500,40,900\n50,110,40,58\n7000,500,40,900\n50,500,130,500\n");
  const auto w = check_envelope(m, shipped(), true);
  ASSERT_EQ(w.size(), 2u);
  // Ordered by field: oil temperature, then torque.
  EXPECT_NE(w[0].find("1 row(s) outside the rating, used because of --allow-outside-rating: oil_temp_C above 120 degC"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("line(s) 5"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("2 row(s) outside the rating, used because of --allow-outside-rating: output_torque_Nm above 5568.15 N m"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("line(s) 2, 4"), std::string::npos) << w[1];
}

TEST(MeasurementEnvelope, WithoutRatingTheBearingCapacityBoundsTheTorque) {
  // Input shaft, one mesh (s1_pinion, r = 27 x 1.86 / cos 18 deg / 2, alpha_t = atan(tan 18 deg / cos 18 deg)):
  // F = T_in / (r cos alpha_t) reaches C0(B11) + C0(B12) = 37.5 + 25 kN at T_out = 62.5 kN r cos(alpha_t) x ratio.
  const double pi = std::acos(-1.0);
  const double r = 0.5e-3 * 27 * 1.86 / std::cos(18 * pi / 180);
  const double alpha_t = std::atan(std::tan(18 * pi / 180) / std::cos(18 * pi / 180));
  const Envelope e = envelope_of(without_rating());
  EXPECT_FALSE(e.rated);
  EXPECT_NEAR(*e.max_output_torque_Nm, 62.5e3 * r * std::cos(alpha_t) * kRatio, 1e-6);  // 13889.5 N m
  // 100 m/s at the pitch circle of s1_pinion, which turns at ratio x output speed.
  EXPECT_NEAR(*e.max_output_speed_rpm, 100.0 / (r * 2 * pi / 60 * kRatio), 1e-6);
  EXPECT_FALSE(e.oil_temp_C.has_value());
}

TEST(MeasurementEnvelope, WithoutRatingRowsBeyondTheImpliedEnvelopeAreWarnedNotRefused) {
  const auto m = map_of("env_implied.csv", "50,110,40,58\n1e12,500,40,900\n20000,500,40,900\n50,5000,40,900\n");
  const auto w = check_envelope(m, without_rating(), false);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("1 row(s) beyond the envelope the gearbox data implies (no rating in"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("output_speed_rpm above 4066"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("line(s) 5"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("2 row(s) beyond the envelope the gearbox data implies"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("output_torque_Nm above 13889.5 N m (mesh force of gear 's1_pinion' = C0 of bearings 'B11' + 'B12' = 62.5 kN)"),
            std::string::npos) << w[1];
  EXPECT_NE(w[1].find("line(s) 3, 4"), std::string::npos) << w[1];
}

TEST(MeasuredRows, CoastLossNotBelowTheInputPowerIsRefused) {
  // -10 N m at 100 rpm in coast: 10 x 100 pi / 30 = 104.72 W enter at the output; 200 W loss is impossible.
  const std::string f = test::write_temp_text("rows_coast.csv", kHeader + "50,110,40,58\n-10,100,40,200\n");
  expect_error<InputError>([&] { read_measured_map(f); }, {f + ":3: loss_W = 200 is not below the input power 104.72 W of this coast row"});
  const std::string ok = test::write_temp_text("rows_coast_ok.csv", kHeader + "-10,100,40,100\n");
  EXPECT_EQ(read_measured_map(ok).points.at(0).op.mode, PowerFlow::Generator);
}

TEST(MeasuredRows, NegativeTorqueInAMotorRowIsRefused) {
  const std::string f = test::write_temp_text("rows_sign.csv", "output_torque_Nm,output_speed_rpm,oil_temp_C,loss_W,mode\n-50,500,40,300,motor\n");
  expect_error<InputError>([&] { read_measured_map(f); }, {f + ":2: output_torque_Nm = -50 is negative (coast) but mode is 'motor'"});
}

TEST(MeasuredRows, NonFiniteAndNonPositiveValuesAreRefused) {
  const std::string inf = test::write_temp_text("rows_inf.csv", kHeader + "inf,500,40,300\n");
  expect_error<InputError>([&] { read_measured_map(inf); }, {inf + ":2: column 'output_torque_Nm': 'inf' is not a number"});
  const std::string neg = test::write_temp_text("rows_neg.csv", kHeader + "50,500,40,-3\n");
  expect_error<InputError>([&] { read_measured_map(neg); }, {neg + ":2: loss_W must be > 0 (got -3)"});
  const std::string stop = test::write_temp_text("rows_stop.csv", kHeader + "50,-500,40,3\n");
  expect_error<InputError>([&] { read_measured_map(stop); }, {stop + ":2: output_speed_rpm must be > 0 (got -500)"});
}

}  // namespace
}  // namespace edrive::analysis
