#include "core/export/export_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/project_files.hpp"
#include "core/io/run_files.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::exports {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  fs::path folder = fs::path(::testing::TempDir()) / ("gac-export-source-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(ExportSource, RunDirectoryGivesItsBestGenome) {
  const fs::path run = freshFolder("run");
  const Project project = sim::test::twoBodyHinge();
  ASSERT_FALSE(io::saveProjectJson(project, run / "project.gac.json").hasErrors());
  const std::vector<double> genome = {0.25, 0.5, 0.75};
  ASSERT_FALSE(io::writeGenomeFile(run / "best.genome.json", genome).hasErrors());
  EXPECT_TRUE(isRunDirectory(run));
  auto source = loadExportSource(run);
  ASSERT_TRUE(source) << source.diagnostics().toString();
  EXPECT_EQ(source->genome, genome);
  ASSERT_TRUE(source->run_directory.has_value());
  EXPECT_EQ(source->problem->dimension(), 3u);
  // --genome wins over the run's best.
  const fs::path other = run / "other.json";
  ASSERT_FALSE(io::writeGenomeFile(other, std::vector<double>{0.1, 0.2, 0.3}).hasErrors());
  auto overridden = loadExportSource(run, other);
  ASSERT_TRUE(overridden) << overridden.diagnostics().toString();
  EXPECT_EQ(overridden->genome, (std::vector<double>{0.1, 0.2, 0.3}));
}

TEST(ExportSource, ProjectUsesItsKeptAnimationOrAsksForAGenome) {
  const fs::path folder = freshFolder("project");
  Project project = sim::test::twoBodyHinge();
  ASSERT_FALSE(io::saveProjectJson(project, folder / "hinge.gac.json").hasErrors());
  EXPECT_FALSE(isRunDirectory(folder));
  auto missing = loadExportSource(folder / "hinge.gac.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.diagnostics().toString().find("pass --genome FILE or a run directory"), std::string::npos)
      << missing.diagnostics().toString();

  project.evolution.animation_genome = {0.9, 0.8, 0.7};
  ASSERT_FALSE(io::saveProjectJson(project, folder / "hinge.gac.json").hasErrors());
  auto kept = loadExportSource(folder);  // the folder holding one .gac.json
  ASSERT_TRUE(kept) << kept.diagnostics().toString();
  EXPECT_EQ(kept->genome, project.evolution.animation_genome);
  EXPECT_NE(kept->genome_origin.find("animation_genome"), std::string::npos);
}

TEST(ExportSource, BadSourcesAreNamed) {
  const fs::path folder = freshFolder("bad");
  auto nowhere = loadExportSource(folder / "nowhere");
  ASSERT_FALSE(nowhere);
  EXPECT_NE(nowhere.diagnostics().toString().find("nowhere"), std::string::npos);

  ASSERT_FALSE(io::saveProjectJson(sim::test::twoBodyHinge(), folder / "hinge.gac.json").hasErrors());
  ASSERT_FALSE(io::writeGenomeFile(folder / "short.json", std::vector<double>{0.5}).hasErrors());
  auto short_genome = loadExportSource(folder / "hinge.gac.json", folder / "short.json");
  ASSERT_FALSE(short_genome);
  EXPECT_NE(short_genome.diagnostics().toString().find("has 1 genes; the project needs 3"), std::string::npos)
      << short_genome.diagnostics().toString();
}

}  // namespace
}  // namespace gac::exports
