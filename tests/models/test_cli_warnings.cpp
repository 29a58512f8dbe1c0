// Warnings through the command-line tool: each distinct warning once at the end of the run, with its count over
// all models and operating points of the command, and the same in the --json summary.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace {

int occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(CliWarnings, MapAtTwoTemperaturesPrintsEachWarningOnceWithItsCount) {
  // 2 temperatures x 2 speeds x 2 torques, motor: 8 operating points. The side Reynolds number
  // Re = w R_t^2 / nu (physics.md 6.2, R_t = 113.613 mm) exceeds 36000 at 900 rpm (94.25 rad/s) and 40 degC
  // (nu = 32 mm2/s): Re = 94.25 * 0.0129079 / 32e-6 = 38017, not at 532 rpm (22473); at 80 degC
  // (nu = 9.655 mm2/s) at both speeds (74 482, 126 003). So 2 + 4 = 6 of 8 points.
  const std::string dir = ::testing::TempDir();
  const auto r = edrive::test::run_cli("map --temps 40,80 --speeds 532,900 --torques 50,189 --modes motor --quiet --out " +
                                       dir + "w_map.csv --json " + dir + "w_map.json");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string line =
      "warning (at 6 of 8 operating points, first at 40 degC, 900 rpm, 50 N m, motor: Re = 38016.9): "
      "bench.gearbox.churning: gear-side Reynolds number Re outside the validity range 10 < Re < 36000";
  EXPECT_EQ(occurrences(r.output, line), 1) << r.output;
  EXPECT_EQ(occurrences(r.output, "gear-side Reynolds number"), 1) << r.output;

  std::ifstream in(dir + "w_map.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("warnings"));
  int found = 0;
  for (const auto& w : j["warnings"]) {
    if (w["message"].get<std::string>().find("10 < Re < 36000") == std::string::npos) continue;
    ++found;
    EXPECT_EQ(w["source"], "bench.gearbox.churning");
    EXPECT_EQ(w["count"], 6);
    EXPECT_EQ(w["of"], 8);
    EXPECT_EQ(w["occasion"], "operating point");
    EXPECT_EQ(w["first"], "40 degC, 900 rpm, 50 N m, motor: Re = 38016.9");
  }
  EXPECT_EQ(found, 1);
}

TEST(CliWarnings, MapAtThreeHundredDegreesReportsTheLubricantRange) {
  // physics.md 2.1: the viscosity fit is used from -10 to 150 degC; at 300 degC nu(BOT350M3) = 0.8943 mm2/s.
  const std::string dir = ::testing::TempDir();
  const auto r = edrive::test::run_cli("map --temps 300 --speeds 900 --torques 50 --modes motor --quiet --out " + dir +
                                       "w300.csv --json " + dir + "w300.json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(occurrences(r.output, "warning (at 1 of 1 operating points, first at 300 degC, 900 rpm, 50 N m, motor: "
                                  "T = 300.0 degC, nu = 0.8943 mm2/s): lubricant BOT350M3: oil temperature outside"),
            1)
      << r.output;
  std::ifstream in(dir + "w300.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GE(j["warnings"].size(), 2u);
}

TEST(CliWarnings, JsonListsOnlyTheWarningsThatHold) {
  // 40 degC, 532 rpm (w = 55.71 rad/s): Re = 22473, Fr = w^2 R_t / g = 35.9, Re_A = w R_p h_t / nu = 1342,
  // Fr_A = w^2 R_p^2 / (g h_t) = 563, all inside physics.md 6.2's ranges; only the geometric ratio b/h_t0 = 7.84 of
  // the bundled wheel is outside at every point (docs/components/churning.md).
  const std::string dir = ::testing::TempDir();
  const auto r = edrive::test::run_cli("map --temps 40 --speeds 532 --torques 189 --modes motor --quiet --out " + dir +
                                       "w0.csv --json " + dir + "w0.json");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir + "w0.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["warnings"].is_array());
  ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"].dump();
  EXPECT_NE(j["warnings"][0]["message"].get<std::string>().find("b/h_t0"), std::string::npos);
}

// --quiet silences the report, not the warnings: they go to stderr for every command. The bundled wheel's
// b/h_t0 = 7.84 is outside physics.md 6.2's 0.45..1.8 at every point, so the diagnosis of the shipped 40 degC
// map (34 points) warns at all of its operating points.
TEST(CliWarnings, QuietCommandsStillShowTheModelWarningsOnStderr) {
  const auto r = edrive::test::run_cli("diagnose --quiet --no-profile --bootstrap 0");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("Diagnosis: which physical effect"), std::string::npos) << r.output;  // the report is silenced
  EXPECT_EQ(occurrences(r.output, "bench.gearbox.churning: teeth width ratio b/h_t0 outside the validity range"), 1)
      << r.output;
}

}  // namespace
