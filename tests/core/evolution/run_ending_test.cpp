#include "core/evolution/run_ending.hpp"

#include <span>
#include <thread>

#include <gtest/gtest.h>

#include "core/evolution/evolution_runner.hpp"
#include "core/ga/analytic_problems.hpp"

namespace gac::evolution {
namespace {

class Sphere : public ga::Problem {
 public:
  std::size_t dimension() const override { return 4; }
  std::unique_ptr<ga::ProblemContext> makeContext() const override { return std::make_unique<Context>(); }

 private:
  struct Context : ga::ProblemContext {
    ga::FitnessResult evaluate(std::span<const double> genome) override { return {ga::sphereFunction(genome), {}}; }
  };
};

GaSettings settings(int generations) {
  GaSettings s;
  s.number_of_individuals = 20;
  s.number_of_generations = generations;
  s.good_solution_value = -1.0;
  s.seed = 3;
  return s;
}

RunEnding runToEnd(RunnerOptions options) {
  Sphere problem;
  EvolutionRunner runner(problem, std::move(options));
  runner.start();
  runner.wait();
  EXPECT_TRUE(runner.status().ending.has_value());
  return runner.status().ending.value_or(RunEnding{});
}

TEST(RunEnding, ARunThatIsNeverGoodEnoughEndsAtItsGenerationLimit) {
  RunnerOptions options;
  options.settings = settings(6);
  RunEnding end = runToEnd(options);
  EXPECT_EQ(end.reason, RunEndReason::GenerationLimit);
  EXPECT_EQ(end.generation, 6);
  EXPECT_NE(describeRunEnding(end).find("generation limit (6)"), std::string::npos) << describeRunEnding(end);
}

TEST(RunEnding, TheFitnessThresholdIsNamedWithTheErrorItMeant) {
  RunnerOptions options;
  options.settings = settings(1000);
  options.settings.good_solution_value = 0.5;  // the sphere's best starts near 1 and soon drops below
  options.best_error_percent = [](std::span<const double> genome) { return 100.0 * ga::sphereFunction(genome); };
  RunEnding end = runToEnd(options);
  EXPECT_EQ(end.reason, RunEndReason::GoodFitness);
  EXPECT_LE(end.best_fitness, 0.5);
  ASSERT_TRUE(end.final_error_percent);
  EXPECT_DOUBLE_EQ(*end.final_error_percent, 100.0 * end.best_fitness);
  const std::string text = describeRunEnding(end);
  EXPECT_NE(text.find("good solution at generation " + std::to_string(end.generation)), std::string::npos) << text;
  EXPECT_NE(text.find("final error"), std::string::npos) << text;
}

TEST(RunEnding, TheErrorThresholdStopsTheRunOnceTheBestMeetsIt) {
  RunnerOptions options;
  options.settings = settings(1000);
  options.settings.good_solution_error_percent = 20.0;
  options.best_error_percent = [](std::span<const double> genome) { return 100.0 * ga::sphereFunction(genome); };
  Sphere problem;
  EvolutionRunner runner(problem, options);
  runner.start();
  runner.wait();
  const RunEnding end = runner.status().ending.value();
  EXPECT_EQ(end.reason, RunEndReason::GoodError);
  ASSERT_TRUE(end.final_error_percent);
  EXPECT_LE(*end.final_error_percent, 20.0);
  EXPECT_LT(end.generation, 1000);
  // It stopped at the first generation whose best met it: the one before did not.
  const auto& history = *runner.snapshot()->history;
  ASSERT_GE(history.best_fitness.size(), 2u);
  EXPECT_GT(100.0 * history.best_fitness[history.best_fitness.size() - 2], 20.0);
  EXPECT_EQ(runner.snapshot()->best_error_percent, end.final_error_percent);
}

TEST(RunEnding, AStopRequestIsSaidToBeAStop) {
  RunnerOptions options;
  options.settings = settings(1000000);
  Sphere problem;
  EvolutionRunner runner(problem, options);
  runner.start();
  runner.waitForGeneration(2);
  runner.requestStop();
  runner.wait();
  EXPECT_EQ(runner.status().ending.value().reason, RunEndReason::Stopped);
}

TEST(RunEnding, WithoutAnErrorThresholdTheErrorNeverStopsARun) {
  GaSettings s = settings(10);
  EXPECT_FALSE(goodByError(0.0, s));
  s.good_solution_error_percent = 1.0;
  EXPECT_TRUE(goodByError(1.0, s));
  EXPECT_FALSE(goodByError(1.01, s));
  EXPECT_FALSE(goodByError(std::nullopt, s));
  EXPECT_EQ(runEndReason(true, false, 10, 0.3, 0.5, s), RunEndReason::GoodError);
  EXPECT_EQ(runEndReason(true, false, 10, 0.3, 2.0, s), RunEndReason::GenerationLimit);
  EXPECT_EQ(runEndReason(false, true, 4, 0.3, 2.0, s), RunEndReason::Stopped);
  EXPECT_EQ(runEndReason(true, false, 4, 0.3, 2.0, s), RunEndReason::Converged);
}

}  // namespace
}  // namespace gac::evolution
