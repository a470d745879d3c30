// The animation a document keeps (evolution.animation_genome): optional in the JSON,
// round-trips bit for bit, and is checked against the task's genome length.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/project_files.hpp"
#include "core/model/validation.hpp"
#include "tests/core/io/rich_project.hpp"

namespace gac::io {
namespace {

/// The rich project keeping an animation of its six genes (1 controlled joint x 3 x 2 steps).
Project keepingAnimation() {
  Project project = testing::richProject();
  project.evolution.animation_genome = {0.1 + 0.2, 1.0 / 3.0, 0.0, 1.0, 0.5, 2.0 / 7.0};
  return project;
}

TEST(KeptAnimation, RoundTripsBitForBit) {
  const Project original = keepingAnimation();
  ASSERT_EQ(original.evolution.animation_genome.size(), original.task.genomeLength());
  EXPECT_EQ(validateProject(original).toString(), "");
  const std::string json = projectToJson(original);
  auto parsed = parseProjectJson(json, "kept.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.diagnostics().toString(), "");
  EXPECT_EQ(parsed->evolution.animation_genome, original.evolution.animation_genome);
  EXPECT_TRUE(parsed.value() == original);
  EXPECT_EQ(projectToJson(parsed.value()), json);
}

TEST(KeptAnimation, IsOptional) {
  const std::string json = projectToJson(testing::richProject());
  EXPECT_EQ(json.find("animation_genome"), std::string::npos);
  auto parsed = parseProjectJson(json, "plain.gac.json");
  ASSERT_TRUE(parsed.ok());
  EXPECT_TRUE(parsed->evolution.animation_genome.empty());
}

/// Loads `text` written to a file, as the editor and the CLI do.
Result<Project> loadText(const std::string& text, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  auto loaded = loadProject(path);
  std::filesystem::remove(path);
  return loaded;
}

TEST(KeptAnimation, AWrongLengthIsAWarningNamingFileAndLine) {
  Project project = keepingAnimation();
  project.evolution.animation_genome.pop_back();
  const std::string json = projectToJson(project);
  auto loaded = loadText(json, "short_animation.gac.json");
  // The document still opens (its task may have changed since), with a clear message.
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  const std::string text = loaded.diagnostics().toString();
  EXPECT_NE(text.find("short_animation.gac.json:"), std::string::npos) << text;
  EXPECT_NE(text.find("/evolution/animation_genome: warning: the kept animation has 5 genes but the task needs 6 "
                      "(1 controlled joints x 3 x 2 time steps)"),
            std::string::npos)
      << text;
  const int line = loaded.diagnostics().items().front().where.line;
  EXPECT_GT(line, 1);
  std::istringstream lines(json);
  std::string wanted;
  for (int i = 0; i < line; ++i) std::getline(lines, wanted);
  EXPECT_NE(wanted.find("animation_genome"), std::string::npos) << "line " << line << ": " << wanted;
}

TEST(KeptAnimation, GenesOutsideTheUnitIntervalAreErrors) {
  Project project = keepingAnimation();
  project.evolution.animation_genome[2] = 1.5;
  auto loaded = loadText(projectToJson(project), "wide_animation.gac.json");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.diagnostics().toString().find("gene 2 of the kept animation must be in [0, 1], got 1.5"),
            std::string::npos)
      << loaded.diagnostics().toString();
}

TEST(KeptAnimation, ANonNumberIsAnError) {
  std::string json = projectToJson(keepingAnimation());
  const auto at = json.find("\"animation_genome\": [");
  ASSERT_NE(at, std::string::npos);
  json.insert(at + std::string("\"animation_genome\": [").size(), "\"x\", ");
  auto parsed = parseProjectJson(json, "text_gene.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.diagnostics().toString().find("/evolution/animation_genome/0: expected a number"), std::string::npos)
      << parsed.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
