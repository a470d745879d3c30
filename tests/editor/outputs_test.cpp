#include <gtest/gtest.h>

#include "editor/app/editor_options.hpp"
#include "editor/app/frame_stats.hpp"
#include "editor/app/json_writer.hpp"
#include "editor/app/state_dump.hpp"
#include "editor/validation_view.hpp"

namespace gac::editor {
namespace {

TEST(FrameStats, MedianPercentileAndMaximum) {
  std::vector<double> times;
  for (int i = 1; i <= 100; ++i) times.push_back(i);
  FrameStats stats = computeFrameStats(times);
  EXPECT_DOUBLE_EQ(stats.median_ms, 50.5);
  EXPECT_DOUBLE_EQ(stats.p95_ms, 95.0);
  EXPECT_DOUBLE_EQ(stats.max_ms, 100.0);
  EXPECT_EQ(computeFrameStats({}).frames, 0u);
  EXPECT_NE(frameStatsJson(stats).find("\"median_ms\": 50.500"), std::string::npos);
}

TEST(JsonWriter, NestsAndEscapes) {
  JsonWriter json;
  json.beginObject();
  json.value("name", "a \"b\"\n");
  json.beginArray("list");
  json.value(nullptr, 1);
  json.value(nullptr, true);
  json.endArray();
  json.value("none", std::optional<double>{});
  json.endObject();
  EXPECT_EQ(json.str(), "{\n  \"name\": \"a \\\"b\\\"\\n\",\n  \"list\": [\n    1,\n    true\n  ],\n  \"none\": null\n}\n");
}

TEST(StateDump, HasTheKeysTestsRelyOn) {
  EditorState state;
  Body body;
  body.name = "Box1";
  state.project.structure.bodies.push_back(body);
  state.selection.selectBody(0);
  std::string dump = stateDumpJson(state);
  for (const char* key : {"\"body_count\": 1", "\"joint_count\": 0", "\"key_pose_count\": 0", "\"generation\": 0",
                          "\"best_fitness\": null", "\"evolution_running\": false", "\"selected\": [\n    \"Box1\"\n  ]"})
    EXPECT_NE(dump.find(key), std::string::npos) << key << "\n" << dump;
}

TEST(EditorOptions, ParsesAndRejects) {
  std::string error;
  auto options = parseEditorOptions({"p.gac.json", "--frames", "5", "--script", "s.txt", "--size", "800x600"}, error);
  ASSERT_TRUE(options) << error;
  EXPECT_EQ(options->project_path, "p.gac.json");
  EXPECT_EQ(options->frames, 5);
  EXPECT_EQ(options->width, 800);
  EXPECT_TRUE(options->automated());
  EXPECT_FALSE(parseEditorOptions({"--frames", "0"}, error));
  EXPECT_FALSE(parseEditorOptions({"--frames"}, error));
  EXPECT_FALSE(parseEditorOptions({"--bogus"}, error));
  EXPECT_NE(error.find("--bogus"), std::string::npos);
  EXPECT_FALSE(parseEditorOptions({"a", "b"}, error));
}

TEST(EditorOptions, ChecksValuesAndSizes) {
  std::string error;
  auto options = parseEditorOptions({"--size", "1024x768", "--autosave-seconds", "2.5", "--headless"}, error);
  ASSERT_TRUE(options) << error;
  EXPECT_EQ(options->width, 1024);
  EXPECT_EQ(options->height, 768);
  EXPECT_EQ(options->autosave_seconds, 2.5);
  EXPECT_TRUE(options->headless);
  EXPECT_FALSE(options->frames.has_value());
  EXPECT_FALSE(parseEditorOptions({"--size", "100x100"}, error));
  EXPECT_NE(error.find("--size"), std::string::npos) << error;
  EXPECT_NE(error.find("320x240"), std::string::npos) << error;
  EXPECT_FALSE(parseEditorOptions({"--size", "800by600"}, error));
  EXPECT_FALSE(parseEditorOptions({"--autosave-seconds", "-1"}, error));
  EXPECT_NE(error.find("--autosave-seconds"), std::string::npos) << error;
  EXPECT_FALSE(parseEditorOptions({"--frames", "many"}, error));
  EXPECT_NE(error.find("--frames: needs a positive whole number, got \"many\""), std::string::npos) << error;
  EXPECT_FALSE(parseEditorOptions({"--frames", "0"}, error));
  EXPECT_NE(error.find("got \"0\""), std::string::npos) << error;
}

TEST(EditorOptions, HelpComesFromTheParser) {
  std::string error;
  for (const char* flag : {"--help", "-h"}) {
    auto options = parseEditorOptions({flag}, error);
    ASSERT_TRUE(options) << error;
    EXPECT_TRUE(options->show_help) << flag;
  }
  const std::string usage = editorUsage();
  for (const char* text : {"gac-editor", "PATH", "--frames", "--script", "--screenshot", "--dump-state", "--frame-stats",
                           "--size", "--headless", "--config-dir", "--autosave-seconds", "--help", "Exit codes"})
    EXPECT_NE(usage.find(text), std::string::npos) << text << "\n" << usage;
}

TEST(ValidationView, ProblemsMapToTheirElements) {
  EXPECT_EQ(placeOfProblem("/structure/bodies/2/mass"), (ProblemPlace{ProblemSubject::Body, 2}));
  EXPECT_EQ(placeOfProblem("/structure/hinges/0"), (ProblemPlace{ProblemSubject::Hinge, 0}));
  EXPECT_EQ(placeOfProblem("/task/key_poses/3/targets/0/body"), (ProblemPlace{ProblemSubject::KeyPose, 3}));
  EXPECT_EQ(placeOfProblem("/task/com_position_goal/target"), (ProblemPlace{ProblemSubject::ComGoal, 0}));
  EXPECT_EQ(placeOfProblem("/task/standard_distance").subject, ProblemSubject::Task);
  EXPECT_EQ(placeOfProblem("/scene/gravity").subject, ProblemSubject::Scene);
}

TEST(ValidationView, ANegativeMassIsReportedAtItsBody) {
  Project project;
  Body a;
  a.name = "A";
  a.position = {0.0, 0.5, 0.0};  // resting on the ground
  Body b;
  b.name = "B";
  b.position = {2.0, 0.5, 0.0};
  b.mass = -1.0;
  project.structure.bodies = {a, b};
  Diagnostics diagnostics = validateForEditor(project);
  auto about_b = problemsAbout(diagnostics, ProblemSubject::Body, 1);
  ASSERT_FALSE(about_b.empty()) << diagnostics.toString();
  EXPECT_NE(about_b[0]->message.find("mass"), std::string::npos);
  EXPECT_TRUE(problemsAbout(diagnostics, ProblemSubject::Body, 0).empty()) << diagnostics.toString();
}

TEST(ValidationView, ProblemsByPathAndInWords) {
  Diagnostics diagnostics;
  diagnostics.error({"walker.gac.json", 12, "/structure/bodies/2/mass"}, "body \"Foot\": mass must be positive, got 0");
  diagnostics.warning({"", 0, "/structure/bodies/1/position"}, "body \"Ball\" starts 0.1 inside the ground");
  diagnostics.error({"", 0, "/structure/hinges/0/limit_low_deg"}, "joint \"Knee\": low limit 120 is above high limit 90");
  diagnostics.error({"", 0, "/task/time_steps/0"}, "time step 1 duration must be positive, got 0");
  EXPECT_TRUE(hasProblemAt(diagnostics, "/structure/bodies/2/mass"));
  EXPECT_TRUE(hasProblemAt(diagnostics, "/structure/bodies/2"));
  EXPECT_FALSE(hasProblemAt(diagnostics, "/structure/bodies/2/mas"));
  EXPECT_FALSE(hasProblemAt(diagnostics, "/structure/bodies/20"));
  EXPECT_FALSE(hasProblemAt(diagnostics, "/structure/bodies/1/mass"));
  EXPECT_EQ(problemSeverityAt(diagnostics, "/structure/bodies/1"), Severity::Warning);
  EXPECT_EQ(problemSeverityAt(diagnostics, "/structure"), Severity::Error);
  EXPECT_EQ(problemSeverityAt(diagnostics, "/scene"), std::nullopt);
  // Errors only, without file, line or path; the rest counted.
  EXPECT_EQ(describeErrors(diagnostics),
            "body \"Foot\": mass must be positive, got 0; joint \"Knee\": low limit 120 is above high limit 90; and 1 more");
  Project project;
  project.structure.bodies.resize(1);
  project.structure.bodies[0].source = {"walker.gac.json", 7, "/structure/bodies/0"};
  EXPECT_EQ(withoutSources(project).structure.bodies[0].source.line, 0);
}

}  // namespace
}  // namespace gac::editor
