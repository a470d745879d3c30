// evolution.optimiser and evolution.cmaes in both formats: round trips, defaults that leave
// thesis files as they are, and bad values reported at their file and line.

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "tests/core/io/rich_project.hpp"
#include "tests/temp_folder.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

using test::TempFolder;

Project cmaesProject() {
  Project project = testing::richProject();
  project.evolution.ga.optimiser = OptimiserKind::Cmaes;
  project.evolution.ga.cmaes = {0, 0.2, true, 3};
  return project;
}

/// Application_inputs.xml as saveThesisFolder writes it.
std::string applicationInputs(const Project& project) {
  for (const auto& [name, text] : thesisXmlFiles(project))
    if (name == "Application_inputs.xml") return text;
  return "";
}

TEST(OptimiserSettings, RoundTripThroughJson) {
  const Project original = cmaesProject();
  const std::string json = projectToJson(original);
  EXPECT_NE(json.find("    \"optimiser\": \"cmaes\",\n    \"cmaes\": {\n      \"population\": 0,\n"
                      "      \"initial_step_size\": 0.2,\n      \"restarts\": true,\n      \"max_restarts\": 3\n    },\n"),
            std::string::npos)
      << json;
  auto parsed = parseProjectJson(json, "cmaes.gac.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.value().evolution.ga.optimiser, OptimiserKind::Cmaes);
  EXPECT_EQ(parsed.value().evolution.ga.cmaes, original.evolution.ga.cmaes);
  EXPECT_TRUE(parsed.value() == original);
}

TEST(OptimiserSettings, RoundTripThroughThesisXml) {
  const Project original = cmaesProject();
  EXPECT_NE(applicationInputs(original).find("<Optimiser name=\"cmaes\" initial_step_size=\"0.2\" max_restarts=\"3\"/>"),
            std::string::npos)
      << applicationInputs(original);
  TempFolder folder("xml");
  ASSERT_FALSE(saveThesisFolder(original, folder.path()).hasErrors());
  auto loaded = loadThesisFolder(folder.path());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  EXPECT_EQ(loaded.value().evolution.ga.optimiser, OptimiserKind::Cmaes);
  EXPECT_EQ(loaded.value().evolution.ga.cmaes, original.evolution.ga.cmaes);
  EXPECT_TRUE(loaded.value() == original);
}

TEST(OptimiserSettings, TheGasDefaultsWriteNoOptimiserElement) {
  Project project = testing::richProject();
  project.evolution.ga.optimiser = OptimiserKind::Ga;
  project.evolution.ga.cmaes = CmaesSettings{};
  EXPECT_EQ(applicationInputs(project).find("Optimiser"), std::string::npos);
  // A GA project that keeps CMA-ES settings for later still says so.
  project.evolution.ga.cmaes.population = 30;
  EXPECT_NE(applicationInputs(project).find("<Optimiser name=\"ga\" population=\"30\"/>"), std::string::npos);
}

TEST(OptimiserSettings, BadJsonValuesNameFileAndLine) {
  const char* text = R"({
  "format_version": 1,
  "structure": {"bodies": [{"name": "A", "position": [0, 2, 0]}]},
  "evolution": {
    "optimiser": "cmaes",
    "cmaes": {
      "population": 1,
      "initial_step_size": 1.5,
      "max_restarts": 99
    }
  }
})";
  auto parsed = parseProjectJson(text, "bad.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics().toString(),
            "bad.gac.json:7: /evolution/cmaes/population: CMA-ES population must be 0 (4 + floor(3 ln n)) or at "
            "least 2, got 1\n"
            "bad.gac.json:8: /evolution/cmaes/initial_step_size: CMA-ES initial_step_size must lie in (0, 1] (gene "
            "units), got 1.5\n"
            "bad.gac.json:9: /evolution/cmaes/max_restarts: CMA-ES max_restarts must be between 0 and 20, got 99\n");
  auto unknown = parseProjectJson(R"({"format_version": 1, "structure": {"bodies": [{"name": "A"}]},
  "evolution": {"optimiser": "pso"}})",
                                  "unknown.gac.json");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.diagnostics().toString().find("unknown.gac.json:2: /evolution/optimiser: unknown optimiser \"pso\""),
            std::string::npos)
      << unknown.diagnostics().toString();
}

TEST(OptimiserSettings, BadXmlValuesNameFileAndLine) {
  TempFolder folder("bad-xml");
  Project project = cmaesProject();
  ASSERT_FALSE(saveThesisFolder(project, folder.path()).hasErrors());
  const fs::path inputs = folder.path() / "Application_inputs.xml";
  std::string text = readTextFile(inputs).value();
  const std::string good = "initial_step_size=\"0.2\"";
  ASSERT_NE(text.find(good), std::string::npos);
  text.replace(text.find(good), good.size(), "initial_step_size=\"-1\"");
  ASSERT_FALSE(writeFileAtomically(inputs, text).hasErrors());
  int line = 1;
  for (std::size_t i = 0; i < text.find("<Optimiser"); ++i) line += text[i] == '\n';
  auto loaded = loadThesisFolder(folder.path());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.diagnostics().toString().find(inputs.string() + ":" + std::to_string(line) +
                                                 ": Optimiser: CMA-ES initial_step_size must lie in (0, 1]"),
            std::string::npos)
      << loaded.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
