// Bad input through the command-line tool: each case fails with a message naming the file and the line or JSON
// field, a non-zero exit code, and no half-written output file.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/models/edited_data_file.h"
#include "tests/test_support.h"

namespace {

using edrive::test::CliRun;
edrive::test::CliRun run(const std::string& args) { return edrive::test::run_cli(args); }

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The bundled data file with one edit applied (the first occurrence of `from` replaced by `to`).
std::string edited_model(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "edit did not apply: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return temp_file(name, text);
}

void expect_failure(const CliRun& r, const std::string& needle) { edrive::test::expect_cli_error(r, {needle}); }

TEST(CliErrors, MalformedJsonNamesLineAndColumn) {
  const std::string f = temp_file("bad1.json", "{\n  \"name\": \"x\",\n  \"gears\": [ 1, ]\n}\n");
  const std::string out = ::testing::TempDir() + "never.csv";
  std::filesystem::remove(out);
  expect_failure(run("map --quiet --model " + f + " --out " + out), f + ":3:");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliErrors, MissingGearFieldNamesThePath) {
  const std::string f = edited_model("bad2.json", R"("m_n_mm": 1.86, )", "");
  expect_failure(run("map --quiet --model " + f), f + ": /gears/0/m_n_mm: required field is missing");
}

TEST(CliErrors, NegativeFaceWidthNamesThePathAndValue) {
  const std::string f = edited_model("bad3.json", R"("b_mm": 42)", "\"b_mm\": -42");
  expect_failure(run("map --quiet --model " + f), f + ": /gears/0/b_mm: must be > 0 (got -42)");
}

TEST(CliErrors, UnknownBearingTypeListsTheAllowedOnes) {
  const std::string f = edited_model("bad4.json", R"("type": "cylindrical_roller")", "\"type\": \"needle_roller\"");
  expect_failure(run("map --quiet --model " + f), f + ": /bearings/2/type: unknown value 'needle_roller' (allowed: deep_groove_ball, cylindrical_roller, tapered_roller)");
}

// Found by fuzzing (tests/fuzz, fuzz_gearbox_spec): a number beyond the range of a double made nlohmann::json throw
// out_of_range, which escaped the reader as an internal error (exit 2) without the file's name.
TEST(CliErrors, NumberTooLargeForADoubleNamesTheFile) {
  const std::string f = edited_model("bad_overflow.json", R"("b_mm": 42)", "\"b_mm\": 1e3082450");
  const CliRun r = run("map --quiet --model " + f);
  expect_failure(r, f + ": malformed JSON: ");
  EXPECT_NE(r.output.find("number overflow"), std::string::npos) << r.output;
  EXPECT_EQ(r.code, 1) << r.output;  // an input error, not an internal one
}

TEST(CliErrors, ImpossibleCentreDistanceNamesTheStage) {
  const std::string f = edited_model("bad5.json", R"("centre_distance_mm": 104.0)", "\"centre_distance_mm\": 90");
  expect_failure(run("map --quiet --model " + f), "stage1");
}

TEST(CliErrors, MeasuredCsvProblemsNameFileAndLine) {
  const std::string missing = temp_file("m1.csv", "output_torque_Nm,output_speed_rpm,loss_W\n50,900,1000\n");
  expect_failure(run("compare --quiet --measured " + missing), missing + ": missing column 'oil_temp_C'");
  const std::string nan = temp_file("m2.csv", "output_torque_Nm,output_speed_rpm,oil_temp_C,loss_W\n50,900,40,1000\n97,900,40,abc\n");
  expect_failure(run("compare --quiet --measured " + nan), nan + ":3: column 'loss_W': 'abc' is not a number");
  const std::string empty = temp_file("m3.csv", "");
  expect_failure(run("compare --quiet --measured " + empty), empty + ": empty file");
  const std::string out = ::testing::TempDir() + "never2.csv";
  std::filesystem::remove(out);
  expect_failure(run("calibrate --measured " + nan + " --factors-out " + out), nan + ":3:");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliErrors, UnknownHiddenEffectIsNamedAndNothingIsWritten) {
  const std::string out = ::testing::TempDir() + "never3.csv";
  std::filesystem::remove(out);
  expect_failure(run("synthesize --effect windag_w3=1 --out " + out), "unknown effect 'windag_w3' (the catalogue has: ");
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_failure(run("synthesize --effect windage_w3=abc --out " + out), "--effect 'windage_w3=abc': beta 'abc' is not a finite number");
  expect_failure(run("synthesize --effect windage_w3=1.5x --out " + out), "--effect 'windage_w3=1.5x': beta '1.5x' is not a finite number");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// `cycle --set NAME=VALUE`: a value with trailing text, NaN, a missing name or '=', and an unknown parameter each
// stop before the run with the option's text (or the parameter's name) in the message.
TEST(CliErrors, CycleParameterOverridesAreCheckedBeforeTheRun) {
  expect_failure(run("cycle --quiet --set vehicle.driver.K_acc=2x"), "--set 'vehicle.driver.K_acc=2x': value '2x' is not a finite number");
  expect_failure(run("cycle --quiet --set vehicle.driver.K_acc=nan"), "--set 'vehicle.driver.K_acc=nan': value 'nan' is not a finite number");
  expect_failure(run("cycle --quiet --set vehicle.driver.K_acc="), "--set 'vehicle.driver.K_acc=': value '' is not a finite number");
  expect_failure(run("cycle --quiet --set =2"), "--set '=2': expected NAME=value");
  expect_failure(run("cycle --quiet --set vehicle.driver.K_acc"), "--set 'vehicle.driver.K_acc': expected NAME=value");
  expect_failure(run("cycle --quiet --set vehicle.driver.K_ac=2"), "vehicle.driver.K_ac");
}

TEST(CliErrors, UnknownCommandAndOptionFailCleanly) {
  // CLI11's parse errors (exit codes 106 and 104 of CLI::ExitCodes: an error, not a crash).
  expect_failure(run("frobnicate"), "A subcommand is required");
  expect_failure(run("map --temps abc"), "Could not convert: --temps = abc");
}

}  // namespace

namespace {

TEST(CliErrors, ThermalRunWithUnsortedTimeNamesFileAndLine) {
  const std::string f = temp_file("bad_run.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,10,100\n5,10,100\n4,10,100\n");
  expect_failure(run("thermal --run " + f), f + ":4:");
}

TEST(CliErrors, TimeSeriesDiagnosisNeedsAMeasuredOilTemperature) {
  const std::string f = temp_file("no_oil_run.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,10,100\n5,10,100\n");
  expect_failure(run("diagnose --runs " + f), "oil_temp_C");
}

TEST(CliErrors, ThermalRunOnADataFileWithoutThermalSectionNamesIt) {
  // Removed, not renamed: an unknown key would be refused before the thermal command looks for the section.
  const std::string f = edrive::test::edited_erad2450("no_thermal.json", [](nlohmann::json& j) { j.erase("thermal"); });
  expect_failure(run("thermal --model " + f), "\"thermal\" section");
}

}  // namespace

// Strict data files and measured rows against the rating (docs/gearbox-template.md "Strictness", "Rating").
namespace {

// A refusal: exit code 1..127 (not a crash, not success) and every fragment in the output.
void expect_refusal(const CliRun& r, const std::vector<std::string>& fragments) { edrive::test::expect_cli_error(r, fragments); }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const std::string kMeasuredHeader = "output_torque_Nm,output_speed_rpm,oil_temp_C,loss_W\n";

TEST(CliErrors, UnknownKeyNamesTheClosestKnownOne) {
  const std::string f = edrive::test::edited_erad2450("cli_unknown.json", [](nlohmann::json& j) { j["stages"][0]["R_a_mu"] = 5; });
  expect_refusal(run("map --quiet --model " + f), {f + ": /stages/0/R_a_mu: unknown key; did you mean 'R_a_um'?"});
  const std::string top = edrive::test::edited_erad2450("cli_unknown_top.json", [](nlohmann::json& j) { j["bearing"] = nlohmann::json::array(); });
  expect_refusal(run("compare --quiet --model " + top), {top + ": /bearing: unknown key; did you mean 'bearings'?"});
}

TEST(CliErrors, ImmersionDeeperThanTheTipRadiusIsRefused) {
  const std::string f = edrive::test::edited_erad2450("cli_depth.json", [](nlohmann::json& j) { j["churning"]["depth_mm"] = 500; });
  expect_refusal(run("map --quiet --model " + f), {f + ": /churning/depth_mm: immersion depth 500 mm exceeds the tip radius d_a/2 = 113.613 mm"});
}

TEST(CliErrors, MeasuredRowOutsideTheRatingIsRefusedByEveryCommand) {
  const std::string m = temp_file("cli_rating.csv", kMeasuredHeader + "50,110,40,58\n1e12,500,40,900\n");
  const std::vector<std::string> why{m + ":3: output_torque_Nm = 1e+12 N m is above the rated 5568.15 N m", "rating/max_input_torque_Nm = 626 N m",
                                     "--allow-outside-rating"};
  const std::string out = ::testing::TempDir() + "never_rating.csv";
  std::filesystem::remove(out);
  const CliRun cmp = run("compare --measured " + m + " --out " + out);
  expect_refusal(cmp, why);
  EXPECT_EQ(cmp.output.find("MAPE"), std::string::npos) << cmp.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_refusal(run("calibrate --measured " + m + " --factors-out " + out), why);
  expect_refusal(run("calibrate --validate " + m + " --factors-out " + out), why);
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_refusal(run("diagnose --measured " + m + " --out " + out), why);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliErrors, AllowOutsideRatingTurnsTheRefusalIntoOneWarningWithTheRowCount) {
  const std::string m = temp_file("cli_allow.csv", kMeasuredHeader + "50,110,40,58\n6000,110,40,900\n100,532,40,700\n6500,110,40,1000\n");
  const std::string out = ::testing::TempDir() + "allowed_compare.csv";
  const std::string js = ::testing::TempDir() + "allowed_compare.json";
  const CliRun cmp = run("compare --quiet --allow-outside-rating --measured " + m + " --out " + out + " --json " + js);
  EXPECT_EQ(cmp.code, 0) << cmp.output;
  EXPECT_EQ(count(cmp.output, "outside the rating"), 1u) << cmp.output;
  // Rows 2 and 4 of the 4 (file lines 3 and 5) exceed 626 N m x 8.895 = 5568.15 N m.
  EXPECT_NE(cmp.output.find("warning (at 2 of 4 measured rows, first at line 3): " + m +
                            ": outside the rating, used because of --allow-outside-rating: output_torque_Nm above 5568.15 N m"),
            std::string::npos) << cmp.output;
  std::ifstream jf(js);
  const nlohmann::json j = nlohmann::json::parse(jf);
  bool in_json = false;
  for (const auto& w : j.at("warnings"))
    in_json = in_json || (w.at("occasion") == "measured row" && w.at("count") == 2 && w.at("of") == 4);
  EXPECT_TRUE(in_json) << j.dump();
  const CliRun cal = run("calibrate --allow-outside-rating --classes mesh --measured " + m + " --factors-out " + ::testing::TempDir() + "allowed_factors.json");
  EXPECT_EQ(cal.code, 0) << cal.output;
  EXPECT_EQ(count(cal.output, "outside the rating"), 1u) << cal.output;
  EXPECT_NE(run("diagnose --help").output.find("--allow-outside-rating"), std::string::npos);
}

TEST(CliErrors, WithoutRatingARowBeyondTheDataEnvelopeIsWarnedWithItsLine) {
  const std::string f = edrive::test::edited_erad2450("cli_norating.json", [](nlohmann::json& j) { j.erase("rating"); });
  const std::string m = temp_file("cli_envelope.csv", kMeasuredHeader + "50,110,40,58\n20000,110,40,900\n");
  const CliRun r = run("compare --quiet --model " + f + " --measured " + m + " --out " + ::testing::TempDir() + "envelope_compare.csv");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning (at 1 of 2 measured rows, first at line 3): " + m + ": beyond the envelope the gearbox data implies"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("output_torque_Nm above 13889.5 N m"), std::string::npos) << r.output;
}

TEST(CliErrors, CoastRowWithLossAboveItsInputPowerIsRefused) {
  const std::string m = temp_file("cli_coast.csv", kMeasuredHeader + "-10,100,40,200\n");
  expect_refusal(run("compare --quiet --allow-outside-rating --measured " + m), {m + ":2: loss_W = 200 is not below the input power 104.72 W"});
}

}  // namespace
