#include "core/evolution/best_evaluation.hpp"

#include <unistd.h>

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "core/evolution/run_session.hpp"
#include "core/evolution/trajectory_recorder.hpp"
#include "core/io/run_files.hpp"
#include "tests/core/fitness/valuation_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::evolution {
namespace {

namespace fs = std::filesystem;

Project walkerToTorsoGoal() {
  Project project = sim::test::walker();
  project.task.body_position_goals.push_back(fitness::testing::positionGoal("torso", {0.0, 0.0, 1.0}));
  return project;
}

TEST(BestEvaluation, SimulatesAGenomeOnceForEveryoneWhoAsksAndAgainOnlyForMore) {
  auto created = fitness::AnimationProblem::create(walkerToTorsoGoal());
  ASSERT_TRUE(created.ok()) << created.diagnostics().toString();
  const auto problem = created.value();
  BestEvaluation best(problem);
  const std::vector<double> genome(problem->dimension(), 0.3), other(problem->dimension(), 0.7);

  const auto plain = best.of(genome);
  EXPECT_EQ(best.of(genome), plain);  // the same genome again: kept
  EXPECT_EQ(best.simulations(), 1);
  EXPECT_FALSE(plain->simulation.trajectory.has_value());

  fitness::EvaluationRequest recording;
  recording.record_trajectory = true;
  const auto recorded = best.of(genome, recording);  // more than was kept: simulated again
  EXPECT_EQ(best.simulations(), 2);
  ASSERT_TRUE(recorded->simulation.trajectory.has_value());
  EXPECT_EQ(best.of(genome), recorded);  // a trajectory too many does no harm
  EXPECT_EQ(best.simulations(), 2);

  // The kept evaluation is the genome's own, bit for bit.
  auto state = problem->makeState();
  EXPECT_EQ(recorded->valuation.fitness, problem->evaluate(genome, *state).valuation.fitness);
  EXPECT_EQ(plain->valuation.fitness, recorded->valuation.fitness);

  const auto moved_on = best.of(other);
  EXPECT_EQ(best.simulations(), 3);
  EXPECT_EQ(moved_on->valuation.fitness, problem->evaluate(other, *state).valuation.fitness);
}

TEST(BestEvaluation, TheEditorsRunSimulatesEachNewBestOnceNotThreeTimesAGeneration) {
  const fs::path directory = fs::temp_directory_path() / ("gac-best-evaluation-test-" + std::to_string(::getpid()));
  fs::remove_all(directory);
  Project project = walkerToTorsoGoal();
  project.evolution.ga.number_of_individuals = 8;
  project.evolution.ga.number_of_generations = 4;
  project.evolution.ga.good_solution_value = -1.0;
  auto prepared = prepareNewRun(project, RunDirectory{directory});
  ASSERT_TRUE(prepared.ok()) << prepared.diagnostics().toString();
  const PreparedRun& run = prepared.value();

  // Wired as the editor's EvolutionWorkspace wires it: the final error, the animation, the files.
  RunnerOptions options = runnerOptionsFor(run, 2);
  options.record_best = makeTrajectoryRecorder(run.best);
  const SnapshotHook write_results = makeRunResultsWriter(run, 2);
  std::vector<std::vector<double>> bests;  // each distinct best genome, in order
  options.after_generation = [&](const EvolutionSnapshot& snapshot, bool finished) {
    if (bests.empty() || bests.back() != snapshot.best_genome) bests.push_back(snapshot.best_genome);
    return write_results(snapshot, finished);
  };
  EvolutionRunner runner(*run.problem, std::move(options));
  runner.start();
  runner.wait();
  ASSERT_EQ(runner.status().file_errors, "");

  const auto snapshot = runner.snapshot();
  ASSERT_NE(snapshot->best_trajectory, nullptr);
  EXPECT_EQ(run.best->simulations(), static_cast<int>(bests.size()));
  // What the files say is still the best's own simulation.
  auto summary = io::readRunSummary(RunDirectory{directory}.summary());
  ASSERT_TRUE(summary.ok()) << summary.diagnostics().toString();
  EXPECT_EQ(summary->best_genome, snapshot->best_genome);
  EXPECT_EQ(summary->final_error_percent, snapshot->best_error_percent);
  auto state = run.problem->makeState();
  EXPECT_EQ(summary->best_fitness, run.problem->evaluate(snapshot->best_genome, *state).valuation.fitness);
  fs::remove_all(directory);
}

}  // namespace
}  // namespace gac::evolution
