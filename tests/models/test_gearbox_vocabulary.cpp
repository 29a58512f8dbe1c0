// The words of a gearbox data file: each word of each field is read into its enum value (and printed back as the
// same word), an absent optional field takes its documented default, and any other word is an error naming the
// file, the field and the allowed words. Each case edits one field of the shipped eRAD2450 file.
#include <gtest/gtest.h>

#include "lib/error.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/models/edited_data_file.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

using json = nlohmann::json;
using gearbox::GearboxSpec;

// For every word of `table`: the file with `put(j, word)` applied reads back `get(spec) == value`.
template <class E, std::size_t N, class Get>
void expect_each_word_read(const std::string& name, const WordTable<E, N>& table, const std::function<void(json&, const std::string&)>& put,
                           Get get) {
  for (const auto& w : table) {
    const std::string word(w.text);
    const auto f = test::edited_erad2450("v_" + name + "_" + word + ".json", [&](json& j) { put(j, word); });
    const GearboxSpec spec = gearbox::read_gearbox_spec(f);
    EXPECT_TRUE(get(spec) == w.value) << name << ": " << word;
    EXPECT_EQ(word_for(w.value, table), w.text);
  }
}

void expect_unknown_word_refused(const std::string& name, const std::function<void(json&)>& edit, const std::string& message) {
  const std::string f = test::edited_erad2450("v_bad_" + name + ".json", edit);
  test::expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, {f + ": " + message});
}

// The rectangular sump of the consistency tests: its floor lies below the tip circle of the stage-2 wheel.
void use_rectangular_sump(json& j) {
  auto& c = j["churning"];
  c.erase("depth_mm");
  c["sump_length_mm"] = 300;
  c["sump_width_mm"] = 100;
  c["sump_floor_below_axis_mm"] = 133.6;
}

TEST(GearboxVocabulary, GearHand) {
  // Both gears of stage 1 swap hands (a pair needs opposite hands).
  expect_each_word_read("hand", gearbox::kGearHandWords,
                        [](json& j, const std::string& w) {
                          j["gears"][0]["hand"] = w;
                          j["gears"][1]["hand"] = w == "right" ? "left" : "right";
                        },
                        [](const GearboxSpec& s) { return s.gears[0].hand; });
}

TEST(GearboxVocabulary, MeshLossMethodAndLossFactorForm) {
  expect_each_word_read("method", gearbox::kMeshLossMethodWords, [](json& j, const std::string& w) { j["stages"][0]["method"] = w; },
                        [](const GearboxSpec& s) { return s.stages[0].method; });
  expect_each_word_read("hv_form", gearbox::kGearLossFactorFormWords, [](json& j, const std::string& w) { j["stages"][1]["hv_form"] = w; },
                        [](const GearboxSpec& s) { return s.stages[1].hv_form; });
}

TEST(GearboxVocabulary, BearingType) {
  // B01 sits on the rotor (no statics, no axial position); Y is required for a tapered roller bearing.
  expect_each_word_read("type", gearbox::kBearingTypeWords,
                        [](json& j, const std::string& w) {
                          j["bearings"][0]["type"] = w;
                          j["bearings"][0]["Y"] = 1.5;
                        },
                        [](const GearboxSpec& s) { return s.bearings[0].type; });
}

TEST(GearboxVocabulary, AxialSupport) {
  expect_each_word_read("axial", gearbox::kAxialSupportWords, [](json& j, const std::string& w) { j["supports"][1]["axial"] = w; },
                        [](const GearboxSpec& s) { return s.supports[1].axial; });
}

TEST(GearboxVocabulary, ChurningLawAndImmersion) {
  expect_each_word_read("churning", gearbox::kChurningLawWords, [](json& j, const std::string& w) { j["churning"]["method"] = w; },
                        [](const GearboxSpec& s) { return s.churning->method; });
  expect_each_word_read("immersion", gearbox::kImmersionModelWords,
                        [](json& j, const std::string& w) {
                          j["churning"]["immersion"] = w;
                          if (w == "rectangular_sump") use_rectangular_sump(j);
                        },
                        [](const GearboxSpec& s) { return s.churning->immersion; });
}

TEST(GearboxVocabulary, LossHeatNode) {
  expect_each_word_read("losses_into", gearbox::kLossHeatNodeWords, [](json& j, const std::string& w) { j["thermal"]["losses_into"] = w; },
                        [](const GearboxSpec& s) { return s.thermal->losses_into; });
}

TEST(GearboxVocabulary, AbsentOptionalWordsTakeTheDocumentedDefaults) {
  const auto f = test::edited_erad2450("v_defaults.json", [](json& j) {
    for (auto& st : j["stages"]) {
      st.erase("method");
      st.erase("hv_form");
    }
    for (auto& g : j["gears"]) {
      g["beta_deg"] = 0;  // spur gears need no hand
      g.erase("hand");
    }
    j["supports"][1].erase("axial");
    j["churning"].erase("method");
    j["churning"].erase("immersion");
    j["thermal"].erase("losses_into");
  });
  const GearboxSpec s = gearbox::read_gearbox_spec(f);
  EXPECT_EQ(s.stages[0].method, MeshLossMethod::Niemann);
  EXPECT_EQ(s.stages[0].hv_form, gear::GearLossFactorForm::RigidSharing);
  EXPECT_EQ(s.gears[0].hand, gear::GearHand::Right);
  EXPECT_EQ(s.supports[1].axial, AxialSupport::LocatingA);
  EXPECT_EQ(s.churning->method, gearbox::ChurningLaw::Changenet);
  EXPECT_EQ(s.churning->immersion, gearbox::ImmersionModel::Given);
  EXPECT_EQ(s.thermal->losses_into, gearbox::LossHeatNode::Steel);
}

TEST(GearboxVocabulary, RequiredWordsMustBeGiven) {
  const std::string f = test::edited_erad2450("v_no_type.json", [](json& j) { j["bearings"][2].erase("type"); });
  test::expect_error<InputError>([&] { gearbox::read_gearbox_spec(f); }, {f + ": /bearings/2/type: required field is missing"});
  const std::string h = test::edited_erad2450("v_no_hand.json", [](json& j) { j["gears"][0].erase("hand"); });
  test::expect_error<InputError>([&] { gearbox::read_gearbox_spec(h); }, {h + ": /gears/0/hand: required field is missing"});
}

TEST(GearboxVocabulary, UnknownWordsAreRefusedNamingTheField) {
  expect_unknown_word_refused("hand", [](json& j) { j["gears"][0]["hand"] = "middle"; },
                              "/gears/0/hand: unknown value 'middle' (allowed: right, left)");
  expect_unknown_word_refused("method", [](json& j) { j["stages"][0]["method"] = "kisssoft"; },
                              "/stages/0/method: unknown value 'kisssoft' (allowed: niemann, sliding_rolling)");
  expect_unknown_word_refused("hv_form", [](json& j) { j["stages"][1]["hv_form"] = "rigid"; },
                              "/stages/1/hv_form: unknown value 'rigid' (allowed: ohlendorf, rigid_sharing, uniform)");
  expect_unknown_word_refused("type", [](json& j) { j["bearings"][2]["type"] = "tapered_roller_pair"; },
                              "/bearings/2/type: unknown value 'tapered_roller_pair' (allowed: deep_groove_ball, cylindrical_roller, tapered_roller)");
  expect_unknown_word_refused("axial", [](json& j) { j["supports"][1]["axial"] = "tapered"; },
                              "/supports/1/axial: unknown value 'tapered' (allowed: locating_a, locating_b, tapered_x, tapered_o)");
  expect_unknown_word_refused("churning", [](json& j) { j["churning"]["method"] = "amesim"; },
                              "/churning/method: unknown value 'amesim' (allowed: changenet, iso_tr14179)");
  expect_unknown_word_refused("immersion", [](json& j) { j["churning"]["immersion"] = "cylindrical_sump"; },
                              "/churning/immersion: unknown value 'cylindrical_sump' (allowed: given, rectangular_sump)");
  expect_unknown_word_refused("losses_into", [](json& j) { j["thermal"]["losses_into"] = "air"; },
                              "/thermal/losses_into: unknown value 'air' (allowed: steel, oil)");
  expect_unknown_word_refused("type_number", [](json& j) { j["bearings"][2]["type"] = 3; }, "/bearings/2/type: must be a string (got 3)");
}

TEST(GearboxVocabulary, WordTableLookups) {
  EXPECT_TRUE(value_for("tapered_roller", gearbox::kBearingTypeWords) == BearingType::TaperedRoller);
  EXPECT_FALSE(value_for("Tapered_Roller", gearbox::kBearingTypeWords).has_value());  // words are case-sensitive
  EXPECT_EQ(word_for(BearingType::TaperedRollerPair, gearbox::kBearingTypeWords), "?");  // no data-file word
  EXPECT_EQ(words_of(gearbox::kLossHeatNodeWords), (std::vector<std::string>{"steel", "oil"}));
}

}  // namespace
}  // namespace edrive
