// `edrive diagnose --apply`: the copy of the data file differs from the user's file in the effect entries only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/diagnose/applied_effects.h"
#include "models/gearbox/gearbox_spec.h"
#include "tests/test_support.h"

namespace edrive::diagnose {
namespace {

const std::string kComment = std::string("\"") + kAppliedEffectsComment + "\"";

std::string apply(const std::string& text, const std::vector<std::pair<std::string, double>>& betas) {
  return apply_effects_to_text(text, betas, "f.json");
}

TEST(AppliedEffects, NoEffectsBlockAddsOneAtTheEndOfTheRoot) {
  const std::string in = "{\n  \"name\": \"x\",\n  \"gears\": [{\"z\": 27, \"b_mm\": 42.0}]\n}\n";
  EXPECT_EQ(apply(in, {{"windage_w3", 0.5}, {"seal_level", -0.25}}),
            "{\n  \"name\": \"x\",\n  \"gears\": [{\"z\": 27, \"b_mm\": 42.0}],\n  \"effects\": {\n    \"comment\": " + kComment +
                ",\n    \"windage_w3\": 0.5,\n    \"seal_level\": -0.25\n  }\n}\n");
}

TEST(AppliedEffects, OneLineFileStaysOnOneLine) {
  EXPECT_EQ(apply("{\"name\": \"x\"}", {{"w", 0.5}}), "{\"name\": \"x\", \"effects\": {\"comment\": " + kComment + ", \"w\": 0.5}}");
}

TEST(AppliedEffects, ExistingBlockWithTheKeyChangesTheValueOnly) {
  const std::string in = "{\n  \"effects\": {\n    \"comment\": " + kComment + ",\n    \"w\": 0.10,\n    \"v\": 2E-1\n  },\n  \"z\": 1\n}";
  EXPECT_EQ(apply(in, {{"w", 0.75}}), "{\n  \"effects\": {\n    \"comment\": " + kComment + ",\n    \"w\": 0.75,\n    \"v\": 2E-1\n  },\n  \"z\": 1\n}");
  EXPECT_EQ(apply(in, {{"w", 0.1}}), in);  // the same beta: not even its spelling changes
}

TEST(AppliedEffects, ExistingBlockWithoutTheKeyGetsItAndTheComment) {
  const std::string in = "{\n  \"effects\": {\n    \"v\": 0.2\n  }\n}\n";
  EXPECT_EQ(apply(in, {{"w", 0.5}}), "{\n  \"effects\": {\n    \"v\": 0.2,\n    \"w\": 0.5,\n    \"comment\": " + kComment + "\n  }\n}\n");
  EXPECT_EQ(apply("{\"effects\": {}}", {{"w", 0.5}}), "{\"effects\": {\"w\": 0.5, \"comment\": " + kComment + "}}");
}

TEST(AppliedEffects, OldCommentIsReplaced) {
  EXPECT_EQ(apply(R"({"effects": {"comment": "mine", "w": 1}})", {}), R"({"effects": {"comment": )" + kComment + R"(, "w": 1}})");
}

TEST(AppliedEffects, EffectsThatIsNotAnObjectIsReplacedByOne) {
  EXPECT_EQ(apply("{\"effects\": null, \"z\": 1}", {{"w", 0.5}}), "{\"effects\": {\"comment\": " + kComment + ", \"w\": 0.5}, \"z\": 1}");
}

TEST(AppliedEffects, MalformedTextIsAnInputErrorNamingTheFile) {
  test::expect_error<InputError>([] { apply("{\"a\": }", {}); }, {"f.json", "malformed JSON"});
  test::expect_error<InputError>([] { apply("[]", {}); }, {"f.json", "root must be an object"});
  test::expect_error<InputError>([] { apply("{\"a\": 1e400}", {}); }, {"f.json", "malformed JSON", "number overflow"});
}

// The input fuzz_applied_effects found (tests/fuzz): the line comment ends at the '\r' for nlohmann::json, so the
// root is the empty object before it and what follows the NUL byte is not read. The effects go into that object;
// every other byte stays.
TEST(AppliedEffects, FuzzFoundCommentEndingAtACarriageReturn) {
  using namespace std::string_literals;
  const std::string head = "\t\t\t{ //\x1a" "e\x01\t\t\t\t\t\t\t", tail = "\r}\0\x07\0{} {\n\"h\": //\n\"niemann\"}"s;
  const std::string out = apply(head + tail, {{"w", 0.5}});
  EXPECT_EQ(out, head + "\n\t\t\t  \"effects\": {\n\t\t\t    \"comment\": " + kComment + ",\n\t\t\t    \"w\": 0.5\n\t\t\t  }" + tail);
}

TEST(AppliedEffects, UnwritableOutputNamesItAndLeavesNoPart) {
  const std::string model = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json";
  const std::string out = ::testing::TempDir() + "no_such_dir/applied.json";
  test::expect_error<InputError>([&] { write_applied_effects(model, out, {{"w", 0.5}}); }, {out, "cannot open for writing"});
  EXPECT_FALSE(std::filesystem::exists(out + ".part"));
  test::expect_error<InputError>([&] { write_applied_effects("missing.json", out, {}); }, {"missing.json"});
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// The lines only in `a` and only in `b` (a longest-common-subsequence diff).
std::pair<std::vector<std::string>, std::vector<std::string>> line_diff(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::vector<int>> lcs(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (std::size_t i = a.size(); i-- > 0;)
    for (std::size_t j = b.size(); j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::vector<std::string> removed, added;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && a[i] == b[j]) { ++i; ++j; }
    else if (j < b.size() && (i == a.size() || lcs[i][j + 1] >= lcs[i + 1][j])) added.push_back(b[j++]);
    else removed.push_back(a[i++]);
  }
  return {removed, added};
}

// The real tool on the shipped measured map: the copy is the shipped file plus an effects block (and the comma
// that separates it), and it is still a valid data file. The fast settings keep the run short.
TEST(AppliedEffects, CliCopyOfTheShippedFileDiffersInTheEffectLinesOnly) {
  const std::string model = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json";
  const std::string out = ::testing::TempDir() + "applied_erad2450.json";
  std::filesystem::remove(out);
  const auto r = test::run_cli("diagnose --no-refit --bootstrap 20 --no-profile --apply " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + ".part"));
  const nlohmann::json fx = nlohmann::json::parse(std::ifstream(out)).at("effects");
  ASSERT_GE(fx.size(), 2U) << "no effect accepted: " << r.output;
  const auto [removed, added] = line_diff(lines_of(model), lines_of(out));
  ASSERT_EQ(removed, std::vector<std::string>{"  ]"});  // the last member before the new one
  ASSERT_EQ(added.size(), fx.size() + 3);
  EXPECT_EQ(added.front(), "  ],");
  EXPECT_EQ(added[1], "  \"effects\": {");
  EXPECT_EQ(added[2], "    \"comment\": " + kComment + ",");
  for (std::size_t k = 3; k + 1 < added.size(); ++k) {
    const std::string id = added[k].substr(5, added[k].find('"', 5) - 5);
    EXPECT_TRUE(fx.contains(id)) << added[k];
    EXPECT_EQ(added[k].rfind("    \"", 0), 0U) << added[k];
  }
  EXPECT_EQ(added.back(), "  }");
  EXPECT_NO_THROW(gearbox::read_gearbox_spec(out));
}

}  // namespace
}  // namespace edrive::diagnose
