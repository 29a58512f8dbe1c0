// json::set_member edits a JSON text byte for byte: only the changed value or the added member differs, in the
// layout of its neighbours; everything else (order, comments, spacing, number spelling) stays.
#include <gtest/gtest.h>

#include <string>

#include "lib/error.h"
#include "models/gearbox/json_text_patch.h"
#include "models/gearbox/json_text_scanner.h"
#include "tests/test_support.h"

namespace edrive::json {
namespace {

std::string set(const std::string& text, const std::vector<std::string>& path, const std::string& key, const nlohmann::ordered_json& v) {
  return set_member(text, path, key, v, "f.json");
}

TEST(JsonTextPatch, OneLineObjectGetsTheMemberWithItsSpacing) {
  EXPECT_EQ(set(R"({"b": 1, "a": "x"})", {}, "c", 2), R"({"b": 1, "a": "x", "c": 2})");
  EXPECT_EQ(set(R"({"b":1,"a":"x"})", {}, "c", 2), R"({"b":1,"a":"x","c":2})");
  EXPECT_EQ(set(R"({ "b" : 1 })", {}, "c", 2), R"({ "b" : 1, "c" : 2 })");
  EXPECT_EQ(set(R"({"b":1})", {}, "c", 2), R"({"b":1,"c":2})");
}

TEST(JsonTextPatch, MultiLineObjectGetsTheMemberOnItsOwnLineAtTheIndentation) {
  const std::string in = "{\n    \"z\": 1.50,\n    \"a\": {\"x\": 1e3}\n}\n";
  EXPECT_EQ(set(in, {}, "m", 0.25), "{\n    \"z\": 1.50,\n    \"a\": {\"x\": 1e3},\n    \"m\": 0.25\n}\n");
}

TEST(JsonTextPatch, NewObjectValueTakesTheLayoutAndKeepsItsOrder) {
  nlohmann::ordered_json block = nlohmann::ordered_json::object();
  block["comment"] = "c";
  block["b"] = 1;
  block["a"] = 2;
  EXPECT_EQ(set("{\n  \"z\": 1\n}", {}, "fx", block), "{\n  \"z\": 1,\n  \"fx\": {\n    \"comment\": \"c\",\n    \"b\": 1,\n    \"a\": 2\n  }\n}");
  EXPECT_EQ(set(R"({"z": 1})", {}, "fx", block), R"({"z": 1, "fx": {"comment": "c", "b": 1, "a": 2}})");
}

TEST(JsonTextPatch, ChangedValueIsReplacedAndAnEqualOneKeepsItsSpelling) {
  const std::string in = "{\"a\": 1.50, \"b\": [1, 2]}\n";
  EXPECT_EQ(set(in, {}, "a", 3), "{\"a\": 3, \"b\": [1, 2]}\n");
  EXPECT_EQ(set(in, {}, "a", 1.5), in);
  EXPECT_EQ(set(in, {}, "b", nlohmann::ordered_json::array({1, 2})), in);
  EXPECT_EQ(set(in, {}, "b", "s"), "{\"a\": 1.50, \"b\": \"s\"}\n");
}

TEST(JsonTextPatch, NestedObjectIsFoundByItsPath) {
  const std::string in = "{\n  \"effects\": {\"comment\": \"x\", \"w\": 0.5},\n  \"after\": {\"w\": 9}\n}";
  EXPECT_EQ(set(in, {"effects"}, "w", 0.25), "{\n  \"effects\": {\"comment\": \"x\", \"w\": 0.25},\n  \"after\": {\"w\": 9}\n}");
  EXPECT_EQ(set(in, {"effects"}, "v", 1), "{\n  \"effects\": {\"comment\": \"x\", \"w\": 0.5, \"v\": 1},\n  \"after\": {\"w\": 9}\n}");
}

TEST(JsonTextPatch, StringsWithBracesQuotesAndEscapesAreSkippedWhole) {
  const std::string in = R"({"s": "a}b{\"c\\", "t": "[\u00e9,", "k\"}": {"x": "}"}, "u": 1})";
  EXPECT_EQ(set(in, {}, "u", 2), R"({"s": "a}b{\"c\\", "t": "[\u00e9,", "k\"}": {"x": "}"}, "u": 2})");
  EXPECT_EQ(set(in, {"k\"}"}, "x", "{"), R"({"s": "a}b{\"c\\", "t": "[\u00e9,", "k\"}": {"x": "{"}, "u": 1})");
  // An escaped key is the same key.
  EXPECT_EQ(set(R"({"\u0063omment": "old"})", {}, "comment", "new"), R"({"\u0063omment": "new"})");
  // A new string value is escaped.
  EXPECT_EQ(set("{}", {}, "q", "say \"}\"\n"), R"({"q": "say \"}\"\n"})");
}

TEST(JsonTextPatch, TrailingNewlineOrNoneIsKept) {
  EXPECT_EQ(set("{\"a\": 1}", {}, "b", 2), "{\"a\": 1, \"b\": 2}");
  EXPECT_EQ(set("{\"a\": 1}\n", {}, "b", 2), "{\"a\": 1, \"b\": 2}\n");
  EXPECT_EQ(set("  {\"a\": 1}  \n\n", {}, "b", 2), "  {\"a\": 1, \"b\": 2}  \n\n");
}

TEST(JsonTextPatch, EmptyObjectsOnOneLineAndOverSeveralLines) {
  EXPECT_EQ(set("{}", {}, "a", 1), "{\"a\": 1}");
  EXPECT_EQ(set("{\n  \"o\": {\n  }\n}", {"o"}, "a", 1), "{\n  \"o\": {\n    \"a\": 1\n  }\n}");
  EXPECT_EQ(set("{\n  // none yet\n}", {}, "a", 1), "{\n  // none yet\n  \"a\": 1\n}");
}

TEST(JsonTextPatch, CommentsStayWhereTheyAre) {
  EXPECT_EQ(set("{\n  \"a\": 1 // one\n}", {}, "b", 2), "{\n  \"a\": 1, // one\n  \"b\": 2\n}");
  EXPECT_EQ(set("{\n  \"a\": 1 /* one */\n}", {}, "b", 2), "{\n  \"a\": 1, /* one */\n  \"b\": 2\n}");
  EXPECT_EQ(set("/* head */ {\"a\": /* x */ 1}", {}, "a", 2), "/* head */ {\"a\": /* x */ 2}");
}

// Found by fuzzing (tests/fuzz, fuzz_applied_effects): nlohmann::json ends a line comment at a carriage return or a
// NUL byte as well as at a line feed; the scanner read on to the next line feed and patched another object.
TEST(JsonTextPatch, LineCommentsEndWhereTheParserEndsThem) {
  using namespace std::string_literals;
  EXPECT_EQ(set("{\r  \"a\": 1 // c\r}", {}, "b", 2), "{\r  \"a\": 1, // c\n  \"b\": 2\r}");
  EXPECT_EQ(set("{ // c\r}", {}, "a", 1), "{ // c\n  \"a\": 1\r}");
  EXPECT_EQ(set("{\n  \"a\": 1 // c\0\n}"s, {}, "b", 2), "{\n  \"a\": 1, // c\0\n  \"b\": 2\n}"s);
  EXPECT_EQ(set("{\"a\": // c\0 1}"s, {}, "a", 2), "{\"a\": // c\0 2}"s);
}

TEST(JsonTextPatch, WindowsLineEndingsAreContinued) {
  EXPECT_EQ(set("{\r\n  \"a\": 1\r\n}\r\n", {}, "b", 2), "{\r\n  \"a\": 1,\r\n  \"b\": 2\r\n}\r\n");
}

TEST(JsonTextPatch, RepeatedKeyEditsTheOneAParserKeeps) {
  EXPECT_EQ(set(R"({"a": 1, "a": 2})", {}, "a", 3), R"({"a": 1, "a": 3})");
}

TEST(JsonTextPatch, ErrorsNameTheFile) {
  test::expect_error<InputError>([] { set(R"({"a": 1})", {"effects"}, "b", 1); }, {"f.json", "/effects", "no such object"});
  test::expect_error<InputError>([] { set(R"({"effects": [1]})", {"effects"}, "b", 1); }, {"f.json", "/effects", "must be an object"});
  test::expect_error<InputError>([] { set(R"([1])", {}, "b", 1); }, {"f.json", "the root", "must be an object"});
  test::expect_error<InputError>([] { set("{\n\"a\": \"open}", {}, "b", 1); }, {"f.json:2:6:", "unterminated string"});
  test::expect_error<InputError>([] { set("{\"a\": [1}", {}, "b", 1); }, {"f.json:1:9:", "unexpected '}'"});
  test::expect_error<InputError>([] { set("{\"a\" 1}", {}, "b", 1); }, {"f.json:1:6:", "':' expected"});
}

TEST(JsonTextScanner, ValueSpansCoverNestedValuesExactly) {
  const std::string text = "\xEF\xBB\xBF { \"a\" : [1, {\"b\": \"]\"}], \"c\": -1.5e+3 , \"d\": true }";
  const TextScanner s(text, "f.json");
  const auto a = s.find({"a"});
  ASSERT_TRUE(a);
  EXPECT_EQ(text.substr(a->begin, a->end - a->begin), "[1, {\"b\": \"]\"}]");
  const auto c = s.find({"c"});
  ASSERT_TRUE(c);
  EXPECT_EQ(text.substr(c->begin, c->end - c->begin), "-1.5e+3");
  EXPECT_FALSE(s.find({"e"}));
  const auto root = s.root();
  EXPECT_EQ(root.begin, 4U);
  EXPECT_EQ(root.end, text.size());
}

}  // namespace
}  // namespace edrive::json
