// The editor's evolution workspace on a real sample: a run on the background thread,
// preview re-simulations, tweaks, injection and locks reaching the runner.

#include "editor/evolution/evolution_workspace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <thread>

#include <unistd.h>

#include "core/evolution/run_results.hpp"
#include "core/io/project_files.hpp"
#include "core/io/run_files.hpp"

namespace gac::editor {
namespace {

using namespace std::chrono_literals;

/// The one-joint sample with a tiny population that never finishes on its own.
Project tinyRun() {
  auto project = io::loadProject(std::string(GAC_SOURCE_DIR) + "/samples/1dof/1dof.gac.json");
  EXPECT_TRUE(project.ok()) << project.diagnostics().toString();
  Project tiny = project.value();
  tiny.evolution.ga.number_of_individuals = 4;
  tiny.evolution.ga.first_generation_factor = 1.0;
  tiny.evolution.ga.selection_rate = 0.25;  // one elite: the best never gets worse
  tiny.evolution.ga.number_of_generations = 100000;
  tiny.evolution.ga.good_solution_value = -1.0;
  tiny.evolution.ga.threads = 2;
  return tiny;
}

/// Where this test program's run directories go (removed when the tests end).
std::filesystem::path scratchRuns() {
  return std::filesystem::temp_directory_path() / ("gac_workspace_test_" + std::to_string(::getpid()));
}

class RemoveScratchRuns : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(scratchRuns()); }
};
const auto* const kRemoveScratchRuns = ::testing::AddGlobalTestEnvironment(new RemoveScratchRuns);

/// A run directory of its own for each start.
RunPlan freshRun() {
  static int count = 0;
  return {scratchRuns() / std::to_string(++count), false};
}

/// Calls update() like the UI does, frame after frame, until `done` or 60 s pass.
bool updateUntil(EvolutionWorkspace& workspace, const std::function<bool()>& done) {
  auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    workspace.update(1.0 / 60.0);
    if (done()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

int generation(const EvolutionWorkspace& workspace) {
  return workspace.snapshot() ? workspace.snapshot()->stats.generation : 0;
}

/// Starts a tiny run in `workspace` and pauses it once generation 1 is done.
::testing::AssertionResult startPaused(EvolutionWorkspace& workspace) {
  if (!workspace.start(tinyRun(), freshRun())) return ::testing::AssertionFailure() << workspace.startError();
  if (!updateUntil(workspace, [&] { return generation(workspace) >= 1; }))
    return ::testing::AssertionFailure() << "no generation in 60 s";
  workspace.pause();
  if (!updateUntil(workspace, [&] { return workspace.paused(); }))
    return ::testing::AssertionFailure() << "not paused in 60 s";
  return ::testing::AssertionSuccess();
}

TEST(EvolutionWorkspace, RunsInTheBackgroundAndPlaysTheBest) {
  EvolutionWorkspace workspace;
  ASSERT_TRUE(workspace.start(tinyRun(), freshRun())) << workspace.startError();
  EXPECT_FALSE(workspace.canStart());
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) >= 3; }));
  EXPECT_TRUE(workspace.running());
  const auto* snapshot = workspace.snapshot();
  EXPECT_EQ(workspace.shown(), ShownIndividual::Best);
  EXPECT_EQ(workspace.shownGenome(), snapshot->best_genome);
  ASSERT_TRUE(workspace.shownTrajectory());
  EXPECT_GT(workspace.playbackDuration(), 4.9);  // the 1dof's 5-s animation
  EXPECT_GT(workspace.rates().evaluations_per_second, 0.0);
  EXPECT_GE(snapshot->history->best_fitness.size(), 3u);
  // Fitness never gets worse from one generation to the next (elitism).
  const auto& best = snapshot->history->best_fitness;
  for (std::size_t i = 1; i < best.size(); ++i) EXPECT_LE(best[i], best[i - 1]) << "generation " << i + 1;
  workspace.stop();
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.canStart(); }));
  EXPECT_EQ(workspace.status().state, evolution::RunnerState::Finished);
  EXPECT_FALSE(workspace.running());
}

TEST(EvolutionWorkspace, PausesAndResumes) {
  EvolutionWorkspace workspace;
  ASSERT_TRUE(startPaused(workspace));
  const int held = generation(workspace);
  // Two settings changes in turn, each waited for: a run that went on after the first would
  // show a later generation in the second one's snapshot (no sleep to hope for it).
  GaSettings settings = tinyRun().evolution.ga;
  for (int generations : {5000, 6000}) {
    settings.number_of_generations = generations;
    workspace.updateSettings(settings);
    ASSERT_TRUE(
        updateUntil(workspace, [&] { return workspace.snapshot()->settings.number_of_generations == generations; }));
    EXPECT_EQ(generation(workspace), held);
    EXPECT_TRUE(workspace.paused());
  }
  EXPECT_TRUE(workspace.running());  // paused counts as an evolution in progress
  workspace.resume();
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) > held; }));
}

TEST(EvolutionWorkspace, AClickedRowIsResimulatedToTheFitnessTheRunGaveIt) {
  EvolutionWorkspace workspace;
  ASSERT_TRUE(startPaused(workspace));
  const evolution::PopulationRow row = workspace.snapshot()->population[2];
  const auto best_trajectory = workspace.shownTrajectory();
  workspace.showPopulationRow(2);
  EXPECT_EQ(workspace.shown(), ShownIndividual::PopulationRow);
  EXPECT_EQ(workspace.shownGenome(), row.genome);
  ASSERT_TRUE(updateUntil(workspace, [&] { return !workspace.previewPending(); }));
  ASSERT_TRUE(workspace.shownTrajectory());
  EXPECT_NE(workspace.shownTrajectory(), best_trajectory);
  // The preview worker's own physics world gives the same bits as the GA's workers.
  ASSERT_TRUE(workspace.shownResult());
  EXPECT_EQ(workspace.shownResult()->fitness, row.fitness);
  EXPECT_EQ(workspace.shownResult()->terms, row.terms);
}

TEST(EvolutionWorkspace, ATweakedGeneIsSimulatedAndCanBeInjected) {
  EvolutionWorkspace workspace;
  ASSERT_TRUE(startPaused(workspace));
  std::vector<double> tweaked = workspace.shownGenome();
  tweaked[0] = tweaked[0] > 0.5 ? 0.1 : 0.9;
  workspace.setGene(0, tweaked[0]);
  EXPECT_EQ(workspace.shown(), ShownIndividual::Tweaked);
  EXPECT_EQ(workspace.shownGenome(), tweaked);
  ASSERT_TRUE(updateUntil(workspace, [&] { return !workspace.previewPending(); }));
  ASSERT_TRUE(workspace.shownResult());
  const double tweaked_fitness = workspace.shownResult()->fitness;

  workspace.injectShown();
  EXPECT_EQ(workspace.injectedCount(), 1);
  // The paused runner applies commands at once and publishes the population with it in.
  auto contains_tweaked = [&] {
    for (const auto& row : workspace.snapshot()->population)
      if (row.genome == tweaked) return row.fitness == tweaked_fitness;
    return false;
  };
  ASSERT_TRUE(updateUntil(workspace, contains_tweaked));
}

TEST(EvolutionWorkspace, ALockedGeneStaysAtItsValueInLaterGenerations) {
  EvolutionWorkspace workspace;
  ASSERT_TRUE(workspace.start(tinyRun(), freshRun())) << workspace.startError();
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) >= 1; }));
  const double best_before = workspace.snapshot()->best_result.fitness;
  workspace.setGene(1, 0.25);
  workspace.setGeneLocked(1, true);
  EXPECT_TRUE(workspace.geneLocked(1));
  int locked_at = generation(workspace);
  ASSERT_TRUE(updateUntil(workspace, [&] {
    const auto* snapshot = workspace.snapshot();
    return !snapshot->locked_genes.empty() && snapshot->stats.generation >= locked_at + 3;
  }));
  const auto* snapshot = workspace.snapshot();
  ASSERT_EQ(snapshot->locked_genes.size(), 1u);
  EXPECT_EQ(snapshot->locked_genes[0].index, 1u);
  EXPECT_EQ(snapshot->locked_genes[0].value, 0.25);
  // The lock never made the best worse (the one elite stays as it was if the lock would);
  // every other individual holds it.
  EXPECT_LE(snapshot->best_result.fitness, best_before);
  int without_lock = 0;
  for (const auto& row : snapshot->population) without_lock += row.genome[1] != 0.25 ? 1 : 0;
  EXPECT_LE(without_lock, 1);
  workspace.setGeneLocked(1, false);
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.snapshot()->locked_genes.empty(); }));
}

TEST(EvolutionWorkspace, SettingsChangesReachTheRun) {
  EvolutionWorkspace workspace;
  Project project = tinyRun();
  ASSERT_TRUE(workspace.start(project, freshRun())) << workspace.startError();
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) >= 1; }));
  project.evolution.ga.number_of_generations = 5000;
  workspace.updateSettings(project.evolution.ga);
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.snapshot()->settings.number_of_generations == 5000; }));
}

TEST(EvolutionWorkspace, SaysWhyAProjectCannotBeEvolved) {
  EvolutionWorkspace workspace;
  Project project = tinyRun();
  project.task.controlled_joints.clear();
  project.evolution.ga.genotype_dimension = 0;
  EXPECT_FALSE(workspace.start(project, freshRun()));
  EXPECT_NE(workspace.startError().find("controls no joint"), std::string::npos) << workspace.startError();
  project = tinyRun();
  project.evolution.ga.number_of_individuals = 1;
  EXPECT_FALSE(workspace.start(project, freshRun()));
  EXPECT_NE(workspace.startError().find("number_of_individuals"), std::string::npos) << workspace.startError();
  EXPECT_TRUE(workspace.canStart());
  EXPECT_FALSE(workspace.hasRun());
}

TEST(EvolutionWorkspace, WritesTheRunDirectoryAfterEveryGenerationAndContinuesIt) {
  EvolutionWorkspace workspace;
  const RunPlan plan = freshRun();
  ASSERT_TRUE(workspace.start(tinyRun(), plan)) << workspace.startError();
  EXPECT_EQ(workspace.runDirectory(), plan.directory);
  const evolution::RunDirectory files{plan.directory};
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) >= 2; }));
  workspace.stop();
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.canStart(); }));
  const int stopped_at = generation(workspace);
  // Every file `gac evolve` writes, for the last generation, and the replay matches it.
  auto summary = io::readRunSummary(files.summary());
  ASSERT_TRUE(summary.ok()) << summary.diagnostics().toString();
  EXPECT_EQ(summary->generations, stopped_at);
  EXPECT_TRUE(summary->interrupted);
  EXPECT_EQ(summary->best_genome, workspace.snapshot()->best_genome);
  EXPECT_TRUE(std::filesystem::exists(files.generationFile()));
  EXPECT_TRUE(std::filesystem::exists(files.log()));
  EXPECT_TRUE(std::filesystem::exists(files.project()));
  auto replay = evolution::replayRun(files);
  ASSERT_TRUE(replay.ok()) << replay.diagnostics().toString();
  EXPECT_TRUE(replay->matches_summary) << replay->mismatch;

  // Continue: the run goes on from its generation file.
  ASSERT_TRUE(workspace.start(tinyRun(), {plan.directory, true})) << workspace.startError();
  ASSERT_TRUE(updateUntil(workspace, [&] { return generation(workspace) > stopped_at; }));
  workspace.stop();
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.canStart(); }));
  summary = io::readRunSummary(files.summary());
  ASSERT_TRUE(summary.ok());
  EXPECT_GT(summary->generations, stopped_at);
  // A new run refuses a directory that holds one.
  EXPECT_FALSE(workspace.start(tinyRun(), plan));
  EXPECT_NE(workspace.startError().find("already holds a run"), std::string::npos) << workspace.startError();
}

TEST(EvolutionWorkspace, PlaysAKeptGenomeWithoutARun) {
  EvolutionWorkspace workspace;
  const std::vector<double> genome{0.6, 0.25, 0.3};
  ASSERT_TRUE(workspace.playGenome(tinyRun(), genome, "the kept animation")) << workspace.startError();
  EXPECT_FALSE(workspace.hasRun());
  EXPECT_EQ(workspace.shown(), ShownIndividual::Loaded);
  ASSERT_TRUE(updateUntil(workspace, [&] { return workspace.shownTrajectory() != nullptr; }));
  EXPECT_EQ(workspace.shownGenome(), genome);
  EXPECT_GT(workspace.playbackDuration(), 4.9);
  ASSERT_TRUE(workspace.shownResult());
  EXPECT_FALSE(workspace.playGenome(tinyRun(), {0.5}, "a short genome"));
  EXPECT_NE(workspace.startError().find("has 1 genes; the document's task needs 3"), std::string::npos)
      << workspace.startError();
  EXPECT_TRUE(workspace.reset());
  EXPECT_FALSE(workspace.shownTrajectory());
}

}  // namespace
}  // namespace gac::editor
