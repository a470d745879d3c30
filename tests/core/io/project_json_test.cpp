#include <gtest/gtest.h>

#include "core/io/project_files.hpp"
#include "core/model/validation.hpp"
#include "tests/core/io/rich_project.hpp"

namespace gac::io {
namespace {

/// The messages of all diagnostics, one per line.
std::string messages(const Diagnostics& diagnostics) { return diagnostics.toString(); }

TEST(ProjectJson, RichProjectIsValid) {
  const Diagnostics problems = validateProject(testing::richProject());
  EXPECT_EQ(problems.toString(), "");
}

TEST(ProjectJson, RoundTripsEveryField) {
  const Project original = testing::richProject();
  const std::string json = projectToJson(original);
  auto parsed = parseProjectJson(json, "rich.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.diagnostics().toString(), "");
  EXPECT_TRUE(parsed.value() == original);
  EXPECT_EQ(projectToJson(parsed.value()), json);
}

TEST(ProjectJson, DefaultProjectRoundTrips) {
  Project original;
  original.structure.bodies.push_back(Body{});
  original.structure.bodies.back().name = "Only";
  auto parsed = parseProjectJson(projectToJson(original), "default.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_TRUE(parsed.value() == original);
}

TEST(ProjectJson, WritesShortArraysOnOneLine) {
  const std::string json = projectToJson(testing::richProject());
  EXPECT_NE(json.find("\"position\": [0.5, 3.25, -1.0]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"colour\": [0.25, 0.5, 0.9]"), std::string::npos);
  EXPECT_EQ(json.rfind("{\n  \"format_version\": 1,\n", 0), 0u);
  EXPECT_EQ(json.back(), '\n');
}

TEST(ProjectJson, MissingKeysTakeDefaults) {
  auto parsed = parseProjectJson(R"({"format_version": 1, "structure": {"bodies": [{"name": "A"}]}})", "min.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed->structure.bodies.size(), 1u);
  EXPECT_EQ(parsed->structure.bodies[0].mass, 1.0);
  EXPECT_EQ(parsed->task.time_steps, std::vector<double>{5.0});
}

TEST(ProjectJson, EmptyFileIsAnError) {
  auto parsed = parseProjectJson("  \n", "empty.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()), "empty.gac.json:1: the file is empty; expected a JSON project object\n");
}

TEST(ProjectJson, MalformedJsonNamesTheLine) {
  auto parsed = parseProjectJson("{\n  \"format_version\": 1,\n  \"name\": \"x\"\n  \"task\": {}\n}\n", "bad.gac.json");
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.diagnostics().items().size(), 1u);
  const std::string text = parsed.diagnostics().items()[0].toString();
  EXPECT_EQ(text.rfind("bad.gac.json:4: malformed JSON: syntax error while parsing object", 0), 0u) << text;
}

TEST(ProjectJson, RootMustBeAnObject) {
  auto parsed = parseProjectJson("[1, 2]", "array.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "array.gac.json:1: /: expected a JSON object holding a GAC project, got array\n");
}

TEST(ProjectJson, UnknownFormatVersionIsAnError) {
  auto parsed = parseProjectJson("{\n  \"format_version\": 2,\n  \"name\": \"future\"\n}", "future.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "future.gac.json:2: /format_version: unknown format_version 2 (this GAC reads format_version 1)\n");
}

TEST(ProjectJson, MissingFormatVersionIsAnError) {
  auto parsed = parseProjectJson("{\"name\": \"old\"}", "old.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "old.gac.json:1: /: missing required key \"format_version\" (this GAC reads format_version 1)\n");
}

TEST(ProjectJson, TypeErrorsNameThePointerAndLine) {
  const char* text = R"({
  "format_version": 1,
  "structure": {
    "bodies": [
      {
        "name": "A",
        "mass": "heavy",
        "position": [1, 2],
        "is_static": 1,
        "shape": "cone"
      }
    ]
  },
  "evolution": {"ga": {"number_of_individuals": 10.5}}
})";
  auto parsed = parseProjectJson(text, "types.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "types.gac.json:7: /structure/bodies/0/mass: expected a number, got the string \"heavy\"\n"
            "types.gac.json:8: /structure/bodies/0/position: expected an array of 3 numbers, got [1,2]\n"
            "types.gac.json:9: /structure/bodies/0/is_static: expected true or false, got the number 1\n"
            "types.gac.json:10: /structure/bodies/0/shape: unknown body type \"cone\" (expected one of: box, sphere)\n"
            "types.gac.json:14: /evolution/ga/number_of_individuals: expected an integer, got the number 10.5\n");
}

TEST(ProjectJson, ABadTripleNamesItsKindAndKeepsTheValue) {
  const char* text = R"({
  "format_version": 1,
  "structure": {"bodies": [{"name": "A", "colour": [0.5, "red", 0]}]},
  "task": {"body_position_goals": [{"body": "A", "use": [true, 1, false]}]}
})";
  auto parsed = parseProjectJson(text, "triples.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "triples.gac.json:3: /structure/bodies/0/colour: expected an array of 3 numbers (r, g, b), got "
            "[0.5,\"red\",0]\n"
            "triples.gac.json:4: /task/body_position_goals/0/use: expected an array of 3 booleans (x, y, z), got "
            "[true,1,false]\n");
}

TEST(ProjectJson, MissingRequiredKeysAreErrors) {
  const char* text = R"({
  "format_version": 1,
  "structure": {
    "bodies": [{"mass": 1}],
    "hinges": [{"name": "J", "body0": "A"}]
  }
})";
  auto parsed = parseProjectJson(text, "req.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "req.gac.json:4: /structure/bodies/0: missing required key \"name\"\n"
            "req.gac.json:5: /structure/hinges/0: missing required key \"body1\"\n");
}

TEST(ProjectJson, UnknownKeysAndDuplicateKeysAreWarnings) {
  const char* text = R"({
  "format_version": 1,
  "colour_scheme": "dark",
  "structure": {"bodies": [{"name": "A", "name": "B", "wings": 2, "position": [0, 0.5, 0]}]}
})";
  auto parsed = parseProjectJson(text, "extra.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed->structure.bodies[0].name, "B");
  EXPECT_EQ(messages(parsed.diagnostics()),
            "extra.gac.json:3: /colour_scheme: warning: unknown key \"colour_scheme\" (ignored)\n"
            "extra.gac.json:4: /structure/bodies/0/name: warning: key appears twice in one object; the last one counts\n"
            "extra.gac.json:4: /structure/bodies/0/wings: warning: unknown key \"wings\" (ignored)\n");
}

TEST(ProjectJson, ValidationProblemsCarryTheValueLine) {
  const char* text = R"({
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "A", "mass": 1, "position": [0, 0.5, 0]},
      {
        "name": "B", "position": [2, 0.5, 0],
        "mass": -2
      }
    ]
  }
})";
  auto parsed = parseProjectJson(text, "mass.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()),
            "mass.gac.json:8: /structure/bodies/1/mass: body \"B\": mass must be positive, got -2\n");
}

TEST(ProjectJson, DeepNestingIsAnErrorNotACrash) {
  const std::string text = "{\"format_version\": 1, \"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  auto parsed = parseProjectJson(text, "deep.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(messages(parsed.diagnostics()), "deep.gac.json:1: objects and arrays nest too deeply for a GAC project\n");
}

TEST(ProjectJson, ReportsEveryProblemNotOnlyTheFirst) {
  const char* text = R"({
  "format_version": 1,
  "structure": {"bodies": [{"name": "A", "mass": 0}, {"name": "A", "radius": 0, "shape": "sphere"}]},
  "evolution": {"ga": {"number_of_individuals": 1}}
})";
  auto parsed = parseProjectJson(text, "many.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics().errorCount(), 4u) << parsed.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
