// Physical consistency of a gearbox data file: each check on a copy of the shipped eRAD2450 file with one edit,
// and the message names the file, the JSON path, the quantity and both numbers.
#include <gtest/gtest.h>

#include "lib/error.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/models/edited_data_file.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

using json = nlohmann::json;

// Reading the copy with `edit` applied fails with every fragment (the file path is prepended to the first).
void expect_refused(const std::string& name, const std::function<void(json&)>& edit, std::vector<std::string> fragments) {
  const std::string f = test::edited_erad2450(name, edit);
  fragments.front() = f + ": " + fragments.front();
  test::expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, fragments);
}

TEST(GearboxConsistency, ImmersionDepthAboveTheTipRadius) {
  // s2_wheel: d_a = 227.226 mm, tip radius 113.613 mm.
  expect_refused("c_depth.json", [](json& j) { j["churning"]["depth_mm"] = 500; },
                 {"/churning/depth_mm: immersion depth 500 mm exceeds the tip radius d_a/2 = 113.613 mm of gear 's2_wheel'"});
}

TEST(GearboxConsistency, ImmersionDepthEqualToTheTipRadiusIsAccepted) {
  const auto f = test::edited_erad2450("c_depth_ok.json", [](json& j) { j["churning"]["depth_mm"] = 113.613; });
  EXPECT_NO_THROW(gearbox::read_gearbox_spec(f));
}

TEST(GearboxConsistency, SumpFloorInsideTheTipCircle) {
  expect_refused("c_sump.json",
                 [](json& j) {
                   auto& c = j["churning"];
                   c.erase("depth_mm");
                   c["immersion"] = "rectangular_sump";
                   c["sump_length_mm"] = 300;
                   c["sump_width_mm"] = 80;
                   c["sump_floor_below_axis_mm"] = 100;
                 },
                 {"/churning/sump_floor_below_axis_mm: sump floor 100 mm below the axis is not below the tip radius d_a/2 = 113.613 mm of gear 's2_wheel'"});
}

TEST(GearboxConsistency, TwoOilFills) {
  expect_refused("c_oil.json", [](json& j) { j["churning"]["oil_volume_l"] = 2.0; },
                 {"/churning/oil_volume_l: oil volume 2 l differs from the thermal model's /thermal/oil/volume_l = 1.2 l"});
}

TEST(GearboxConsistency, RootDiameterNotBelowTip) {
  expect_refused("c_root.json", [](json& j) { j["gears"][1]["d_f_mm"] = 160; },
                 {"/gears/1/d_f_mm: root diameter 160 mm is not below the tip diameter d_a_mm = 158.08 mm"});
}

TEST(GearboxConsistency, TipInsideTheBaseCircle) {
  // s1_pinion: d_b = z m_n / cos(beta) cos(alpha_t) = 49.969 mm.
  expect_refused("c_base.json", [](json& j) { j["gears"][0]["d_a_mm"] = 49.5; },
                 {"/gears/0/d_a_mm: tip diameter 49.5 mm is not above the base diameter 49.969 mm"});
}

TEST(GearboxConsistency, GearsOverlapOnTheirShaft) {
  // s2_pinion moved to 60 mm: 51 mm wide, 20 mm from s1_wheel (39 mm wide): 20 < (51 + 39) / 2.
  expect_refused("c_gears.json", [](json& j) { j["gears"][2]["x_mm"] = 60; },
                 {"/gears/2/x_mm: gear 's2_pinion' (x 60 mm, width 51 mm) overlaps gear 's1_wheel' (x 40 mm, width 39 mm) on shaft 'intermediate'"});
}

TEST(GearboxConsistency, GearRunsIntoABearingOnItsShaft) {
  // s1_pinion (42 mm wide) moved to 20 mm: 10 mm from the cylindrical roller bearing B11 (16 mm wide) < (42 + 16) / 2.
  expect_refused("c_gear_bearing.json", [](json& j) { j["gears"][0]["x_mm"] = 20; },
                 {"/gears/0/x_mm: gear 's1_pinion' (x 20 mm, width 42 mm) overlaps bearing 'B11' (x 10 mm, width 16 mm) on shaft 'input'"});
}

TEST(GearboxConsistency, CentreDistanceBelowTheSumOfTheBaseRadii) {
  expect_refused("c_a90.json", [](json& j) { j["stages"][0]["centre_distance_mm"] = 90; },
                 {"/stages/0/centre_distance_mm: centre distance 90 mm of stage 'stage1' is not above the sum of the base radii r_b1 + r_b2 = 98.087 mm"});
}

TEST(GearboxConsistency, CentreDistanceBeyondTheTipRadii) {
  // (58.411 + 158.08) / 2 = 108.2455 mm.
  expect_refused("c_a110.json", [](json& j) { j["stages"][0]["centre_distance_mm"] = 110; },
                 {"/stages/0/centre_distance_mm: centre distance 110 mm of stage 'stage1' is not below the sum of the tip radii 108.246 mm"});
}

TEST(GearboxConsistency, PinionTipHitsTheWheelRoot) {
  // 103.5 - 58.411/2 - 148.73/2 = -0.0705 mm.
  expect_refused("c_clear1.json", [](json& j) { j["stages"][0]["centre_distance_mm"] = 103.5; },
                 {"/stages/0/centre_distance_mm: root clearance a - d_a/2 ('s1_pinion') - d_f/2 ('s1_wheel') = 103.5 - 29.2055 - 74.365 = -0.070 mm must be > 0"});
}

TEST(GearboxConsistency, WheelTipHitsThePinionRoot) {
  // 104 - 158.08/2 - 50.5/2 = -0.29 mm.
  expect_refused("c_clear2.json", [](json& j) { j["gears"][0]["d_f_mm"] = 50.5; },
                 {"/stages/0/centre_distance_mm: root clearance a - d_a/2 ('s1_wheel') - d_f/2 ('s1_pinion') = 104 - 79.04 - 25.25 = -0.290 mm must be > 0"});
}

TEST(GearboxConsistency, MeshingFacesDoNotOverlapAxially) {
  // s1_wheel at -10 mm: 50 mm from the pinion at 40 mm, more than (42 + 39) / 2 = 40.5 mm.
  expect_refused("c_axial.json", [](json& j) { j["gears"][1]["x_mm"] = -10; },
                 {"/gears/1/x_mm: the faces of 's1_pinion' (x 40 mm, width 42 mm) and 's1_wheel' (x -10 mm, width 39 mm) of stage 'stage1' do not overlap axially"});
}

TEST(GearboxConsistency, PressureAnglesOfAPairDiffer) {
  expect_refused("c_alpha.json", [](json& j) { j["gears"][1]["alpha_n_deg"] = 20; },
                 {"/stages/0/wheel: normal pressure angle 20 deg differs from the pinion's 18 deg"});
}

TEST(GearboxConsistency, ContactRatioBelowOneNamesTheStage) {
  // A pinion tip of 54 mm barely passes the working pitch circle (52.98 mm): eps_alpha < 1.
  expect_refused("c_eps.json", [](json& j) { j["gears"][0]["d_a_mm"] = 54; },
                 {"/stages/0: gear pair 'stage1': transverse contact ratio eps_alpha = "});
}

TEST(GearboxConsistency, ShaftWithTwoSupports) {
  expect_refused("c_sup2.json",
                 [](json& j) { j["supports"].push_back({{"shaft", "input"}, {"bearing_a", "B11"}, {"bearing_b", "B12"}}); },
                 {"/supports/3/shaft: shaft 'input' already has a support (/supports/0)"});
}

TEST(GearboxConsistency, SupportWithOneBearingTwice) {
  expect_refused("c_supsame.json", [](json& j) { j["supports"][0]["bearing_b"] = "B11"; },
                 {"/supports/0/bearing_b: the same bearing 'B11' as bearing_a"});
}

TEST(GearboxConsistency, SupportBearingsOverlapAxially) {
  // B22 moved to 25 mm: 15 mm from B21, less than (23 + 23) / 2 = 23 mm (tapered: no gear-bearing check interferes).
  expect_refused("c_bear.json", [](json& j) { j["bearings"][5]["x_mm"] = 25; },
                 {"/supports/1/bearing_b: bearing 'B22' (x 25 mm, width 23 mm) overlaps bearing 'B21' (x 10 mm, width 23 mm)"});
}

TEST(GearboxConsistency, ShaftCoupledToItself) {
  expect_refused("c_couple.json", [](json& j) { j["couplings"][0]["b"] = "input"; }, {"/couplings/0/b: couples shaft 'input' to itself"});
}

TEST(GearboxConsistency, OutputShaftIsTheInputShaft) {
  expect_refused("c_io.json", [](json& j) { j["output_shaft"] = "input"; }, {"/output_shaft: 'input' is also the input shaft"});
}

TEST(GearboxConsistency, ReferencesMustExist) {
  expect_refused("c_ref_shaft.json", [](json& j) { j["gears"][0]["shaft"] = "inptu"; }, {"/gears/0/shaft: unknown shaft 'inptu'"});
  expect_refused("c_ref_gear.json", [](json& j) { j["churning"]["gear"] = "s3_wheel"; }, {"/churning/gear: unknown gear 's3_wheel'"});
  expect_refused("c_ref_bearing.json", [](json& j) { j["supports"][1]["bearing_a"] = "B23"; }, {"/supports/1/bearing_a: unknown bearing 'B23'"});
  expect_refused("c_ref_lub.json", [](json& j) { j["bearings"][0]["lubricant"] = "fett"; }, {"/bearings/0/lubricant: unknown lubricant 'fett'"});
}

TEST(GearboxConsistency, DuplicateIds) {
  expect_refused("c_dup.json", [](json& j) { j["bearings"][1]["id"] = "B01"; }, {"/bearings/1/id: 'B01' is used twice"});
}

TEST(GearboxRating, TheShippedRatingIsRead) {
  const auto g = gearbox::read_gearbox_spec(test::shipped_erad2450());
  ASSERT_TRUE(g.rating.has_value());
  EXPECT_EQ(g.rating->max_input_torque_Nm, 626.0);
  EXPECT_EQ(g.rating->max_input_speed_rpm, 16500.0);
  ASSERT_TRUE(g.rating->oil_temp_C.has_value());
  EXPECT_EQ(g.rating->oil_temp_C->first, 0.0);
  EXPECT_EQ(g.rating->oil_temp_C->second, 120.0);
}

TEST(GearboxRating, BadRatingValuesAreRefused) {
  expect_refused("r_temp.json", [](json& j) { j["rating"]["oil_temp_C"] = {120, 0}; }, {"/rating/oil_temp_C: low end 120 must be below the high end 0"});
  expect_refused("r_temp1.json", [](json& j) { j["rating"]["oil_temp_C"] = 40; }, {"/rating/oil_temp_C: must be a pair of numbers [low, high] (got 40)"});
  expect_refused("r_neg.json", [](json& j) { j["rating"]["max_input_torque_Nm"] = -626; }, {"/rating/max_input_torque_Nm: must be > 0 (got -626)"});
  expect_refused("r_empty.json", [](json& j) { j["rating"] = {{"comment", "nothing"}}; }, {"/rating: a rating needs at least one limit"});
}

}  // namespace
}  // namespace edrive
