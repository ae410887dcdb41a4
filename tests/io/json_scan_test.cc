// scan_json: nesting depth and the top-level members' kinds, from the text alone.
#include "io/json_scan.h"

#include <gtest/gtest.h>

#include <string>

namespace untangle::io {
namespace {

JsonScan scan(const std::string& text, int max_depth = 64) { return scan_json(text.data(), text.size(), max_depth); }

TEST(JsonScan, DepthIsTheDeepestOpenBracket) {
  // Exactly at the limit passes; one more level stops the scan at the bracket that passed it.
  for (int levels = 1; levels <= 70; ++levels) {
    const std::string text = "{\"a\":" + std::string(levels - 1, '[') + std::string(levels - 1, ']') + "}";
    const JsonScan s = scan(text, 64);
    EXPECT_EQ(s.too_deep, levels > 64) << levels;
    if (s.too_deep) {
      EXPECT_EQ(s.too_deep_at, 5u + 63u);  // "{\"a\":" then 63 brackets reach depth 64
      EXPECT_EQ(s.too_deep_in, "a");
    }
  }
  // Closing brackets bring the depth down again: many shallow siblings are no depth.
  std::string wide = "[";
  for (int i = 0; i < 10000; ++i) wide += "[[1]],";
  wide += "0]";
  EXPECT_FALSE(scan(wide, 3).too_deep);
}

TEST(JsonScan, BracketsInsideStringsDoNotCount) {
  EXPECT_FALSE(scan("{\"a\": \"[[[[[[[[[[{{{{{\"}", 2).too_deep);
  // An escaped quote does not end the string; an escaped backslash before a quote does.
  EXPECT_FALSE(scan(R"({"a": "\"[[[[[["})", 2).too_deep);
  EXPECT_TRUE(scan(R"({"a": "\\", "b": [[[]]]})", 2).too_deep);
  EXPECT_FALSE(scan(R"({"a": "\\\"[[[["})", 2).too_deep);
}

TEST(JsonScan, TopLevelMembersAndTheKindOfTheirValues) {
  const JsonScan s = scan(R"( { "asset": {"version": "2.0", "nodes": {}}, "nodes" : [ ], "scene":0,
                               "animations": {"x": [1]}, "k\"ey": "v", "n": null } )");
  ASSERT_EQ(s.top_members.size(), 6u);
  const std::pair<const char*, char> want[] = {{"asset", '{'},      {"nodes", '['},     {"scene", '0'},
                                               {"animations", '{'}, {"k\\\"ey", '"'}, {"n", 'n'}};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s.top_members[i].key, want[i].first) << i;
    EXPECT_EQ(s.top_members[i].first, want[i].second) << i;
  }
  // Members of nested objects ("nodes" inside "asset") are not top-level.
  EXPECT_TRUE(scan("[1, {\"a\": 2}]").top_members.empty());
}

TEST(JsonScan, LongestSkinJointsArray) {
  // Only "joints" of an object in the top-level "skins" counts: not a "joints" elsewhere, not the
  // elements of nested arrays, not an empty array.
  const JsonScan s = scan(R"({"skins": [{"joints": [0, 1, 2], "extras": {"joints": [1, 2, 3, 4, 5]}},
                                        {"name": "b", "joints": [ 3 , [4, 5, 6, 7, 8], "x,y", 9 ]}, {"joints": []}],
                              "nodes": [{"joints": [1, 2, 3, 4, 5, 6, 7]}]})");
  EXPECT_EQ(s.largest_skin_joints, 4u);
  EXPECT_EQ(scan(R"({"skins": [{"joints": []}]})").largest_skin_joints, 0u);
  EXPECT_EQ(scan(R"({"a": {"skins": [{"joints": [1, 2]}]}})").largest_skin_joints, 0u);
}

TEST(JsonScan, MalformedTextEndsTheScanWithoutHarm) {
  for (const std::string text : {"", "}", "]]]]", "{\"a\":", "{\"unterminated", "{\"a\" \"b\" : : , ,}", "\\"})
    EXPECT_FALSE(scan(text).too_deep) << text;
}

}  // namespace
}  // namespace untangle::io
