#include "core/fitness/animation_problem.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/fitness/valuation_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::fitness {
namespace {

using ::testing::HasSubstr;

Project walkerWithGoal() {
  Project project = sim::test::walker();
  project.task.body_position_goals.push_back(testing::positionGoal("torso", {0.0, 0.0, 2.0}));
  project.task.energy_minimised = true;
  return project;
}

std::shared_ptr<const AnimationProblem> makeProblem(const Project& project, std::optional<StartState> start = {}) {
  auto problem = AnimationProblem::create(project, std::move(start));
  EXPECT_TRUE(problem.ok()) << problem.diagnostics().toString();
  return problem.value();
}

std::vector<double> someGenome(std::size_t length) {
  std::vector<double> genome(length);
  for (std::size_t i = 0; i < length; ++i) genome[i] = 0.15 + 0.7 * static_cast<double>((i * 7) % 11) / 10.0;
  return genome;
}

TEST(AnimationProblem, ReportsTaskProblemsWhenCreated) {
  Project project = walkerWithGoal();
  project.task.body_position_goals[0].body = "head";
  auto problem = AnimationProblem::create(project);
  ASSERT_FALSE(problem.ok());
  EXPECT_THAT(problem.diagnostics().toString(), HasSubstr("head"));
}

TEST(AnimationProblem, HasTheGenomeLengthAndTermsOfTheTask) {
  const auto problem = makeProblem(walkerWithGoal());
  EXPECT_EQ(problem->dimension(), 4u * 3u * 2u);
  EXPECT_EQ(problem->termNames(), (std::vector<std::string>{"position:torso", "path_penalty", "energy", "blow_up"}));
}

TEST(AnimationProblem, ContextsGiveTheSameBitsAsAFreshWorld) {
  const auto problem = makeProblem(walkerWithGoal());
  const auto genome = someGenome(problem->dimension());
  auto context = problem->makeContext();
  const ga::FitnessResult first = context->evaluate(genome);
  std::vector<double> other = genome;  // something else in between must not matter
  other[0] = 0.9;
  context->evaluate(other);
  const ga::FitnessResult again = context->evaluate(genome);
  EXPECT_EQ(first, again);
  auto state = problem->makeState();
  const AnimationEvaluation fresh = problem->evaluate(genome, *state);
  EXPECT_EQ(first.fitness, fresh.valuation.fitness);
  EXPECT_EQ(first.terms, fresh.valuation.terms);
  EXPECT_GT(first.terms[2], 0.0);  // the walker moved: it has kinetic energy
  EXPECT_DOUBLE_EQ(fresh.valuation.end_time, 2.0);
  EXPECT_FALSE(fresh.simulation.stopped_early);
}

TEST(AnimationProblem, RobustStepsValueTheMeanOverEveryStepAndShowTheProjectsStep) {
  Project project = walkerWithGoal();
  Project at_robust_step = project;
  at_robust_step.scene.physics_step = 1.0 / 200.0;
  const auto genome = someGenome(makeProblem(project)->dimension());
  auto evaluate = [&](const Project& p) {
    const auto problem = makeProblem(p);
    auto state = problem->makeState();
    return problem->evaluate(genome, *state);
  };
  const AnimationEvaluation alone = evaluate(project);
  const AnimationEvaluation other = evaluate(at_robust_step);
  ASSERT_NE(alone.valuation.fitness, other.valuation.fitness);  // the step changes the outcome

  project.scene.robust_steps = {1.0 / 200.0};
  const auto robust = makeProblem(project);
  auto state = robust->makeState();
  const AnimationEvaluation mean = robust->evaluate(genome, *state);
  EXPECT_DOUBLE_EQ(mean.valuation.fitness, (alone.valuation.fitness + other.valuation.fitness) / 2.0);
  for (std::size_t i = 0; i < mean.valuation.terms.size(); ++i)
    EXPECT_DOUBLE_EQ(mean.valuation.terms[i], (alone.valuation.terms[i] + other.valuation.terms[i]) / 2.0);
  EXPECT_EQ(mean.valuation.final_error_percent, alone.valuation.final_error_percent);
  EXPECT_EQ(mean.simulation.final_frame.positions, alone.simulation.final_frame.positions);
  // What the optimiser sees is the same mean, whatever the context evaluated before.
  auto context = robust->makeContext();
  context->evaluate(std::vector<double>(robust->dimension(), 0.9));
  EXPECT_EQ(context->evaluate(genome).fitness, mean.valuation.fitness);
}

TEST(AnimationProblem, TheGoalTermIsTheTorsosDistanceFromItsTarget) {
  const auto problem = makeProblem(walkerWithGoal());
  auto state = problem->makeState();
  EvaluationRequest request;
  request.record_trajectory = true;
  const AnimationEvaluation evaluation = problem->evaluate(someGenome(problem->dimension()), *state, request);
  ASSERT_TRUE(evaluation.simulation.trajectory.has_value());
  const auto& frames = evaluation.simulation.trajectory->frames;
  const Vec3 start = frames.front().positions[0];
  const Vec3 end = evaluation.simulation.final_frame.positions[0];
  const Vec3 target{start.x, start.y, start.z + 2.0};
  const double distance =
      std::sqrt((end.x - target.x) * (end.x - target.x) + (end.y - target.y) * (end.y - target.y) +
                (end.z - target.z) * (end.z - target.z));
  EXPECT_NEAR(evaluation.valuation.terms[0], distance / 10.0, 1e-12);
  ASSERT_TRUE(evaluation.valuation.final_error_percent.has_value());
  EXPECT_NEAR(*evaluation.valuation.final_error_percent, 100.0 * distance / 2.0, 1e-9);
}

TEST(AnimationProblem, AbortModeStopsTheSimulation) {
  Project project = walkerWithGoal();
  project.task.penalty_mode = PenaltyMode::Abort;
  project.task.body_position_goals[0].max_distance = {1e-4, 0.0, 0.0};  // any sideways sway
  project.task.penalty_check_interval = 0.05;
  const auto problem = makeProblem(project);
  auto state = problem->makeState();
  const AnimationEvaluation evaluation = problem->evaluate(someGenome(problem->dimension()), *state);
  EXPECT_TRUE(evaluation.valuation.aborted);
  EXPECT_TRUE(evaluation.simulation.stopped_early);
  EXPECT_LT(evaluation.valuation.end_time, 2.0);
  EXPECT_GT(evaluation.valuation.fitness, kAbortPenalty);
  EXPECT_LT(evaluation.valuation.fitness, kBlowUpFitness);
}

TEST(AnimationProblem, EvaluationsStartFromALoadedEnvironmentState) {
  const Project project = walkerWithGoal();
  const auto problem = makeProblem(project);
  auto state = problem->makeState();
  EvaluationRequest request;
  request.capture_final_state = true;
  const AnimationEvaluation first = problem->evaluate(someGenome(problem->dimension()), *state, request);
  ASSERT_TRUE(first.final_state.has_value());

  const auto chained = makeProblem(project, StartState{*first.final_state, "first.state.json"});
  auto chained_state = chained->makeState();
  request.record_trajectory = true;
  const AnimationEvaluation second = chained->evaluate(someGenome(chained->dimension()), *chained_state, request);
  const Vec3 start = second.simulation.trajectory->frames.front().positions[0];
  EXPECT_NEAR(start.z, first.simulation.final_frame.positions[0].z, 1e-5);
  EXPECT_NEAR(start.x, first.simulation.final_frame.positions[0].x, 1e-5);

  sim::EnvironmentState wrong = *first.final_state;
  wrong.bodies[0].name = "ghost";
  auto rejected = AnimationProblem::create(project, StartState{wrong, "wrong.state.json"});
  ASSERT_FALSE(rejected.ok());
  EXPECT_THAT(rejected.diagnostics().toString(), HasSubstr("wrong.state.json"));
}

}  // namespace
}  // namespace gac::fitness
