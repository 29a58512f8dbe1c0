// Unknown keys in JSON data files are errors naming the file, the JSON path and the closest known key
// (docs/gearbox-template.md "Strictness"); "comment" is allowed everywhere.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "lib/error.h"
#include "models/analysis/map_io.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/gearbox/json_reader.h"
#include "models/gearbox/spelling.h"
#include "tests/models/edited_data_file.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

using test::edited_erad2450;
using test::expect_error;

TEST(Spelling, EditDistanceIgnoresCase) {
  EXPECT_EQ(json::edit_distance("R_a_mu", "R_a_um"), 2u);  // two substitutions
  EXPECT_EQ(json::edit_distance("bearing", "bearings"), 1u);
  EXPECT_EQ(json::edit_distance("D_MM", "d_mm"), 0u);
  EXPECT_EQ(json::edit_distance("", "abc"), 3u);
  EXPECT_EQ(json::edit_distance("kitten", "sitting"), 3u);
}

TEST(Spelling, SuggestsOnlyCloseNames) {
  EXPECT_EQ(json::closest_name("bearing", {"gears", "bearings", "seals"}), "bearings");
  // "depth" is 4 edits from "gear" (limit max(2, 5/3) = 2): no suggestion.
  EXPECT_FALSE(json::closest_name("depth", {"gear", "method"}).has_value());
  // 12 characters allow 4 edits: "oil_volume_m" -> "oil_volume_l" (1).
  EXPECT_EQ(json::closest_name("oil_volume_m", {"oil_volume_l", "method"}), "oil_volume_l");
}

TEST(JsonNode, AskedKeysIncludingAbsentOptionalOnesAreKnown) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"a": 1, "sub": {"x": 2, "comment": "ok"}, "comment": "top"})");
  const json::Node root(doc, "f.json", "");
  EXPECT_EQ(root.number("a"), 1.0);
  EXPECT_EQ(root.child("sub").number_or("x", 0.0), 2.0);
  EXPECT_EQ(root.number_or("absent", 7.0), 7.0);
  EXPECT_NO_THROW(root.check_known_keys());
}

TEST(JsonNode, UnknownKeyNamesPathAndClosestAskedSibling) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"list": [{"R_a_um": 1}, {"R_a_mu": 5}]})");
  const json::Node root(doc, "f.json", "");
  for (const auto& n : root.array("list")) (void)n.number_or("R_a_um", 0.5);
  expect_error<InputError>([&] { root.check_known_keys(); }, {"f.json: /list/1/R_a_mu: unknown key; did you mean 'R_a_um'?"});
}

TEST(JsonNode, UnknownKeyWithoutCloseSiblingListsTheKnownOnes) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"zzz": 1, "name": "x"})");
  const json::Node root(doc, "f.json", "");
  (void)root.string("name");
  expect_error<InputError>([&] { root.check_known_keys(); }, {"f.json: /zzz: unknown key (known here: name, comment)"});
}

TEST(JsonNode, UnreadSubtreeOfAKnownKeyIsCheckedAndRawSubtreesAreNot) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"sub": {"y": 1}, "blob": {"anything": 1}})");
  const json::Node root(doc, "f.json", "");
  (void)root.has("sub");  // asked about, but nothing inside it was read
  (void)root.child("blob").raw();
  expect_error<InputError>([&] { root.check_known_keys(); }, {"f.json: /sub/y: unknown key"});
}

TEST(JsonNode, KeysOfAMapAreKnownExceptThatCommentIsSkipped) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"m": {"oil": 1, "grease": 2, "comment": "c"}})");
  const json::Node root(doc, "f.json", "");
  EXPECT_EQ(root.child("m").keys(), (std::vector<std::string>{"grease", "oil"}));
  EXPECT_NO_THROW(root.check_known_keys());
}

TEST(StrictGearboxFile, TheShippedFileLoads) { EXPECT_NO_THROW(gearbox::read_gearbox_spec(test::shipped_erad2450())); }

TEST(StrictGearboxFile, MisspelledStageKeyIsRefused) {
  const auto f = edited_erad2450("strict_stage.json", [](nlohmann::json& j) { j["stages"][0]["R_a_mu"] = 5; });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, {f + ": /stages/0/R_a_mu: unknown key; did you mean 'R_a_um'?"});
}

TEST(StrictGearboxFile, MisspelledTopLevelKeyIsRefused) {
  const auto f = edited_erad2450("strict_top.json", [](nlohmann::json& j) { j["bearing"] = nlohmann::json::array(); });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, {f + ": /bearing: unknown key; did you mean 'bearings'?"});
}

TEST(StrictGearboxFile, MisspelledKeysInLubricantThermalAndRatingAreRefused) {
  const auto lub = edited_erad2450("strict_lub.json", [](nlohmann::json& j) { j["lubricants"]["oil"]["walter_c"] = 0.8; });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(lub); }, {lub + ": /lubricants/oil/walter_c: unknown key; did you mean 'walther_c'?"});
  const auto th = edited_erad2450("strict_thermal.json", [](nlohmann::json& j) { j["thermal"]["oil"]["fill_temp_K"] = 288; });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(th); }, {th + ": /thermal/oil/fill_temp_K: unknown key; did you mean 'fill_temp_C'?"});
  const auto rt = edited_erad2450("strict_rating.json", [](nlohmann::json& j) { j["rating"]["max_input_speed"] = 1; });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(rt); }, {rt + ": /rating/max_input_speed: unknown key; did you mean 'max_input_speed_rpm'?"});
}

TEST(StrictGearboxFile, CommentsAreAllowedEverywhere) {
  const auto f = edited_erad2450("strict_comments.json", [](nlohmann::json& j) {
    j["comment"] = "top";
    j["lubricants"]["comment"] = "map of lubricants";
    j["gears"][0]["comment"] = "gear";
    j["thermal"]["steel"]["comment"] = "steel";
    j["assumptions"][0]["comment"] = "kept";
  });
  EXPECT_NO_THROW(gearbox::read_gearbox_spec(f));
}

TEST(StrictGearboxFile, FieldsOfTheOtherImmersionModelAreRefused) {
  const auto f = edited_erad2450("strict_sump.json", [](nlohmann::json& j) { j["churning"]["sump_width_mm"] = 80; });
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); },
                           {f + ": /churning/sump_width_mm: only used with \"immersion\": \"rectangular_sump\""});
}

TEST(StrictGearboxFile, DuplicateKeyIsRefusedWithItsPath) {
  // nlohmann::json alone would keep the second value (24 mm) without a word.
  std::ifstream in(test::shipped_erad2450());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(R"("b_mm": 42)");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, R"("b_mm": 42, "b_mm": 24)");
  const auto f = test::write_temp_text("strict_duplicate.json", text);
  expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, {f + ": /gears/0/b_mm: duplicate key"});
  const auto nested = test::write_temp_text("strict_duplicate2.json", R"({"a": [1, {"x": 1}, [2, {"y": 1, "y": 2}]]})");
  expect_error<InputError>([&] { json::parse_file(nested); }, {nested + ": /a/2/1/y: duplicate key"});
}

TEST(StrictFactorsFile, UnknownKeyIsRefused) {
  const auto f = test::write_temp_text("strict_factors.json", R"({"factors": {"mesh": 1.1}, "factor": {"seals": 2}})");
  expect_error<InputError>([&] { analysis::read_factors(f); }, {f + ": /factor: unknown key; did you mean 'factors'?"});
  const auto ok = test::write_temp_text("ok_factors.json", R"({"factors": {"mesh": 1.1, "comment": "c"}, "comment": "written by calibrate"})");
  EXPECT_EQ(analysis::read_factors(ok).at("mesh"), 1.1);
}

}  // namespace
}  // namespace edrive
