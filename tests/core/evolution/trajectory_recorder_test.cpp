#include "core/evolution/trajectory_recorder.hpp"

#include <gtest/gtest.h>

#include "core/evolution/evolution_runner.hpp"
#include "tests/core/fitness/valuation_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::evolution {
namespace {

TEST(TrajectoryRecorder, TheRunnersSnapshotCarriesTheBestAnimationAtPlaybackRate) {
  Project project = sim::test::walker();
  project.task.body_position_goals.push_back(fitness::testing::positionGoal("torso", {0.0, 0.0, 1.0}));
  auto created = fitness::AnimationProblem::create(project);
  ASSERT_TRUE(created.ok()) << created.diagnostics().toString();
  const auto problem = created.value();

  RunnerOptions options;
  options.settings.number_of_individuals = 6;
  options.settings.number_of_generations = 2;
  options.settings.good_solution_value = -1.0;
  options.threads = 2;
  options.record_best = makeTrajectoryRecorder(std::make_shared<BestEvaluation>(problem));
  EvolutionRunner runner(*problem, options);
  runner.start();
  runner.wait();
  const auto snapshot = runner.snapshot();
  ASSERT_NE(snapshot->best_trajectory, nullptr);
  const sim::Trajectory& trajectory = *snapshot->best_trajectory;
  EXPECT_EQ(trajectory.rate, project.scene.playback_rate);
  ASSERT_GE(trajectory.frames.size(), 120u);  // 2 s at 60 frames per second
  EXPECT_DOUBLE_EQ(trajectory.frames.back().time, 2.0);

  // The recording is the best individual's own animation: its end is where the valuation looked.
  auto state = problem->makeState();
  const auto evaluation = problem->evaluate(snapshot->best_genome, *state);
  EXPECT_EQ(evaluation.valuation.fitness, snapshot->best_result.fitness);
  EXPECT_EQ(trajectory.frames.back().positions[0], evaluation.simulation.final_frame.positions[0]);
}

}  // namespace
}  // namespace gac::evolution
