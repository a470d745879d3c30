#include "editor/export/animation_export_job.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/core/export/export_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::editor {
namespace {

namespace fs = std::filesystem;
using exports::ExportFormat;

TEST(AnimationExportChoices, TheExtensionPicksTheFormatAndPngFollowsTheChoice) {
  EXPECT_EQ(animationExportFormatFor("a/walk.json", ExportFormat::Csv), std::nullopt);
  EXPECT_EQ(animationExportFormatFor("walk.trajectory.json", std::nullopt), std::nullopt);
  EXPECT_EQ(animationExportFormatFor("walk.GLB", std::nullopt), ExportFormat::Glb);
  EXPECT_EQ(animationExportFormatFor("walk.bvh", ExportFormat::Mp4), ExportFormat::Bvh);
  EXPECT_EQ(animationExportFormatFor("walk.png", ExportFormat::Plot), ExportFormat::Plot);
  EXPECT_EQ(animationExportFormatFor("walk.png", ExportFormat::Gif), ExportFormat::Filmstrip);
  EXPECT_EQ(animationExportFormatFor("walk", ExportFormat::Gif), ExportFormat::Gif);
  EXPECT_EQ(animationExportChoices().size(), 9u);
  EXPECT_STREQ(animationExportLabel(std::nullopt), "Trajectory JSON");
  EXPECT_STREQ(animationExportLabel(ExportFormat::Gltf), "glTF");
}

TEST(AnimationExportChoices, ChangingTheFormatChangesTheExtensionOnly) {
  EXPECT_EQ(withExportExtension("animation.trajectory.json", ExportFormat::Csv), "animation.csv");
  EXPECT_EQ(withExportExtension("walk.csv", std::nullopt), "walk.trajectory.json");
  EXPECT_EQ(withExportExtension("/tmp/runs/walk.gif", ExportFormat::Mp4), "/tmp/runs/walk.mp4");
  EXPECT_EQ(withExportExtension("walk.v2", ExportFormat::Bvh), "walk.v2.bvh");  // not ours: kept
  EXPECT_EQ(withExportExtension("", ExportFormat::Filmstrip), "animation.png");
}

TEST(AnimationExportJob, FilesAreWrittenAtOnceAndProblemsSaySo) {
  const auto animation = exports::test::recordProject(sim::test::walker(), 2, {30.0, 0.5});
  const fs::path folder = fs::path(::testing::TempDir()) / "gac-animation-export-job";
  fs::remove_all(folder);
  fs::create_directories(folder);
  AnimationExportRequest request;
  request.project = animation.project;
  request.trajectory = std::make_shared<const sim::Trajectory>(animation.trajectory());
  request.format = ExportFormat::Bvh;
  request.path = folder / "walk.bvh";
  auto job = AnimationExportJob::start(request);
  ASSERT_TRUE(job->finished());
  EXPECT_FALSE(job->failed()) << job->message();
  EXPECT_FALSE(job->isVideo());
  std::ifstream bvh(folder / "walk.bvh");
  std::string first;
  std::getline(bvh, first);
  EXPECT_EQ(first, "HIERARCHY");

  request.format = std::nullopt;  // the trajectory JSON
  request.path = folder / "walk.trajectory.json";
  EXPECT_FALSE(AnimationExportJob::start(request)->failed());
  EXPECT_TRUE(fs::exists(folder / "walk.trajectory.json"));

  // The document changed since the animation was shown: another structure.
  AnimationExportRequest other = request;
  other.format = ExportFormat::Csv;
  other.path = folder / "other.csv";
  other.project.structure.bodies.pop_back();  // the right foot
  other.project.structure.fixed_joints.pop_back();
  other.project.task.foot_bodies.pop_back();
  auto refused = AnimationExportJob::start(other);
  EXPECT_TRUE(refused->failed());
  EXPECT_NE(refused->message().find("another structure"), std::string::npos) << refused->message();
  EXPECT_FALSE(fs::exists(folder / "other.csv"));

  // A plot needs a run directory.
  request.format = ExportFormat::Plot;
  request.path = folder / "fitness.png";
  auto plot = AnimationExportJob::start(request);
  EXPECT_TRUE(plot->failed());
  EXPECT_NE(plot->message().find("run directory"), std::string::npos);
}

}  // namespace
}  // namespace gac::editor
