#include "core/io/json_locations.hpp"

#include <gtest/gtest.h>

namespace gac::io {
namespace {

TEST(JsonLocations, MapsEveryPointerToItsLine) {
  const char* text = "{\n  \"a\": 1,\n  \"b\": [\n    {\"c\": true},\n    [2, 3]\n  ],\n  \"d/e~f\": {}\n}\n";
  const JsonLocations locations = locateJsonValues(text);
  EXPECT_EQ(locations.lines.at(""), 1);
  EXPECT_EQ(locations.lines.at("/a"), 2);
  EXPECT_EQ(locations.lines.at("/b"), 3);
  EXPECT_EQ(locations.lines.at("/b/0"), 4);
  EXPECT_EQ(locations.lines.at("/b/0/c"), 4);
  EXPECT_EQ(locations.lines.at("/b/1"), 5);
  EXPECT_EQ(locations.lines.at("/b/1/1"), 5);
  EXPECT_EQ(locations.lines.at("/d~1e~0f"), 7);
  EXPECT_TRUE(locations.duplicate_keys.empty());
}

TEST(JsonLocations, DecodesEscapedKeysAndNotesDuplicates) {
  const JsonLocations locations = locateJsonValues("{\"\\u00e9\\\"\": 1, \"x\": 2,\n \"x\": 3}");
  EXPECT_EQ(locations.lines.at("/\xc3\xa9\""), 1);
  ASSERT_EQ(locations.duplicate_keys.size(), 1u);
  EXPECT_EQ(locations.duplicate_keys[0], "/x");
  EXPECT_EQ(locations.lines.at("/x"), 2);
}

TEST(JsonLocations, StopsAtTheDepthLimit) {
  const std::string text = std::string(100000, '[') + std::string(100000, ']');
  const JsonLocations locations = locateJsonValues(text, 64);
  EXPECT_TRUE(locations.too_deep);
  EXPECT_EQ(locations.lines.size(), 65u);
  EXPECT_FALSE(locateJsonValues("[[[]]]", 3).too_deep);
  EXPECT_TRUE(locateJsonValues("[[[[1]]]]", 3).too_deep);
}

TEST(JsonLocations, LineOfOffset) {
  EXPECT_EQ(lineOfOffset("a\nb\nc", 0), 1);
  EXPECT_EQ(lineOfOffset("a\nb\nc", 2), 2);
  EXPECT_EQ(lineOfOffset("a\nb\nc", 99), 3);
}

}  // namespace
}  // namespace gac::io
