#include "core/evolution/evolution_runner.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "core/ga/analytic_problems.hpp"
#include "core/ga/genetic_algorithm.hpp"

namespace gac::evolution {
namespace {

// The sphere function with its value as the only term.
class SphereWithTerms : public ga::Problem {
 public:
  explicit SphereWithTerms(std::size_t dimension, int throw_at_evaluation = -1)
      : dimension_(dimension), throw_at_(throw_at_evaluation) {}
  std::size_t dimension() const override { return dimension_; }
  std::vector<std::string> termNames() const override { return {"sphere"}; }
  std::unique_ptr<ga::ProblemContext> makeContext() const override { return std::make_unique<Context>(*this); }
  /// Every evaluation so far, on any thread.
  std::uint64_t evaluations() const { return evaluations_.load(); }

 private:
  class Context : public ga::ProblemContext {
   public:
    explicit Context(const SphereWithTerms& problem) : problem_(problem) {}
    ga::FitnessResult evaluate(std::span<const double> genome) override {
      const double f = ga::sphereFunction(genome);
      ++problem_.evaluations_;
      if (problem_.throw_at_ >= 0 && ++count_ > problem_.throw_at_) throw std::runtime_error("physics exploded");
      return {f, {f}};
    }

   private:
    const SphereWithTerms& problem_;
    int count_ = 0;
  };
  std::size_t dimension_;
  int throw_at_;
  mutable std::atomic<std::uint64_t> evaluations_{0};
};

GaSettings smallSettings(int generations) {
  GaSettings settings;
  settings.number_of_individuals = 20;
  settings.number_of_generations = generations;
  settings.good_solution_value = -1.0;  // never "good enough": runs every generation
  settings.seed = 7;
  return settings;
}

// Polls until `done` holds (the runner's state changes asynchronously).
template <typename Predicate>
bool eventually(Predicate done) {
  for (int i = 0; i < 20000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

/// A run of 1000000 generations: it goes on until the test stops it.
RunnerOptions endlessRun() {
  RunnerOptions options;
  options.settings = smallSettings(1000000);
  return options;
}

/// Starts `runner` paused: it runs generation 1 and waits there.
::testing::AssertionResult startPaused(EvolutionRunner& runner) {
  runner.pause();
  runner.start();
  if (eventually([&] { return runner.status().state == RunnerState::Paused; })) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the runner did not pause";
}

TEST(EvolutionRunner, RunsToTheLastGenerationAndPublishesHistory) {
  SphereWithTerms problem(5);
  RunnerOptions options;
  options.settings = smallSettings(12);
  options.threads = 2;
  EvolutionRunner runner(problem, options);
  EXPECT_EQ(runner.status().state, RunnerState::NotStarted);
  EXPECT_EQ(runner.snapshot(), nullptr);
  runner.start();
  runner.wait();
  EXPECT_EQ(runner.status().state, RunnerState::Finished);
  auto snapshot = runner.snapshot();
  ASSERT_NE(snapshot, nullptr);
  EXPECT_EQ(snapshot->stats.generation, 12);
  EXPECT_EQ(snapshot->term_names, std::vector<std::string>{"sphere"});
  ASSERT_EQ(snapshot->history->generation.size(), 12u);
  EXPECT_EQ(snapshot->history->best_genome.back(), snapshot->best_genome);
  for (std::size_t i = 1; i < snapshot->history->best_fitness.size(); ++i)
    EXPECT_LE(snapshot->history->best_fitness[i], snapshot->history->best_fitness[i - 1]);  // elitism
  EXPECT_EQ(snapshot->population.size(), 20u);
  EXPECT_EQ(snapshot->population.front().fitness, snapshot->best_result.fitness);
  EXPECT_EQ(snapshot->best_result.terms[0], snapshot->best_result.fitness);
}

TEST(EvolutionRunner, GivesTheSameRunAsTheAlgorithmDrivenDirectly) {
  SphereWithTerms problem(5);
  ga::GeneticAlgorithm direct(problem, smallSettings(8), 1);
  direct.run();
  RunnerOptions options;
  options.settings = smallSettings(8);
  options.threads = 2;
  EvolutionRunner runner(problem, options);
  runner.start();
  runner.wait();
  EXPECT_EQ(runner.snapshot()->best_genome, direct.population().best().genome);
  EXPECT_EQ(runner.snapshot()->best_result, direct.population().best().result);
}

TEST(EvolutionRunner, PausesBetweenGenerationsAndResumes) {
  SphereWithTerms problem(5);
  EvolutionRunner runner(problem, endlessRun());
  runner.start();
  runner.pause();
  ASSERT_TRUE(eventually([&] { return runner.status().state == RunnerState::Paused; }));
  const int paused_at = runner.status().generation;
  // Paused means between generations: not one evaluation beyond the last finished one, which
  // a runner that only reported the pause and went on would already have started.
  ASSERT_TRUE(runner.snapshot());
  EXPECT_EQ(runner.snapshot()->stats.generation, paused_at);
  EXPECT_EQ(problem.evaluations(), runner.snapshot()->stats.evaluations);
  // And it stays paused: woken by a command, it applies it, publishes and waits again. Two
  // round trips in turn, so a runner that went on to a generation after the first command
  // would show it in the second command's snapshot, whatever the timing.
  for (double range : {0.3, 0.4}) {
    GaSettings changed = smallSettings(1000000);
    changed.mutation_range = range;
    runner.updateSettings(changed);
    ASSERT_TRUE(eventually([&] { return runner.snapshot()->settings.mutation_range == range; }));
    EXPECT_EQ(runner.snapshot()->stats.generation, paused_at);
    EXPECT_EQ(runner.status().state, RunnerState::Paused);
  }
  EXPECT_EQ(problem.evaluations(), runner.snapshot()->stats.evaluations);
  runner.resume();
  runner.waitForGeneration(paused_at + 2);
  EXPECT_GE(runner.status().generation, paused_at + 2);
  runner.requestStop();
  runner.wait();
  EXPECT_EQ(runner.status().state, RunnerState::Finished);
  EXPECT_TRUE(runner.status().stop_requested);
  EXPECT_LT(runner.status().generation, 1000000);
}

TEST(EvolutionRunner, StopWhilePausedEndsTheRun) {
  SphereWithTerms problem(5);
  EvolutionRunner runner(problem, endlessRun());
  ASSERT_TRUE(startPaused(runner));
  EXPECT_EQ(runner.status().generation, 1);
  runner.requestStop();
  runner.wait();
  EXPECT_EQ(runner.status().state, RunnerState::Finished);
  EXPECT_EQ(runner.status().generation, 1);
}

TEST(EvolutionRunner, AppliesCommandsBetweenGenerations) {
  SphereWithTerms problem(4);
  EvolutionRunner runner(problem, endlessRun());
  ASSERT_TRUE(startPaused(runner));
  // The optimum itself, injected while paused, becomes the best at once.
  runner.injectGenome({0.5, 0.5, 0.5, 0.5});
  ASSERT_TRUE(eventually([&] { return runner.snapshot()->best_result.fitness < 1e-9; }));
  EXPECT_EQ(runner.snapshot()->best_genome, (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
  runner.lockGene(2, 0.25);
  ASSERT_TRUE(eventually([&] { return runner.snapshot()->locked_genes.size() == 1; }));
  GaSettings changed = smallSettings(1000000);
  changed.mutation_range = 0.05;
  runner.updateSettings(changed);
  ASSERT_TRUE(eventually([&] { return runner.snapshot()->settings.mutation_range == 0.05; }));
  runner.injectGenome({0.5});  // wrong length: rejected, reported, the run goes on
  ASSERT_TRUE(eventually([&] { return !runner.status().command_errors.empty(); }));
  const int generation = runner.status().generation;
  runner.resume();
  auto later = runner.waitForGeneration(generation);
  // The lock never makes the best worse: the optimum stays as it was; every new individual
  // holds the locked gene.
  EXPECT_EQ(later->best_genome, (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
  int holding = 0;
  for (const PopulationRow& row : later->population) holding += row.genome[2] == 0.25 ? 1 : 0;
  EXPECT_GE(holding, static_cast<int>(later->population.size()) - 2);
  runner.requestStop();
  runner.wait();
}

TEST(EvolutionRunner, RethrowsTheWorkersErrorToTheCaller) {
  SphereWithTerms problem(3, /*throw_at_evaluation=*/30);
  RunnerOptions options;
  options.settings = smallSettings(50);
  options.threads = 2;
  EvolutionRunner runner(problem, options);
  runner.start();
  EXPECT_THROW(runner.wait(), std::runtime_error);
  EXPECT_EQ(runner.status().state, RunnerState::Failed);
  EXPECT_EQ(runner.status().error, "physics exploded");
}

TEST(EvolutionRunner, ResumingFromASnapshotEqualsTheUnbrokenRun) {
  SphereWithTerms problem(5);
  RunnerOptions unbroken_options;
  unbroken_options.settings = smallSettings(10);
  EvolutionRunner unbroken(problem, unbroken_options);
  unbroken.start();
  unbroken.wait();

  ga::GeneticAlgorithm first_half(problem, smallSettings(10), 1);
  first_half.initialise();
  for (int i = 0; i < 4; ++i) first_half.step();
  RunnerOptions resumed_options;
  resumed_options.settings = smallSettings(10);
  resumed_options.resume_from = first_half.snapshot();
  resumed_options.threads = 2;
  EvolutionRunner resumed(problem, resumed_options);
  resumed.start();
  resumed.wait();
  EXPECT_EQ(resumed.snapshot()->stats.generation, 10);
  EXPECT_EQ(resumed.snapshot()->best_genome, unbroken.snapshot()->best_genome);
  EXPECT_EQ(resumed.snapshot()->best_result, unbroken.snapshot()->best_result);
}

TEST(EvolutionRunner, RecordsTheBestIndividualOnlyWhenItChanges) {
  SphereWithTerms problem(5);
  int recordings = 0;
  RunnerOptions options;
  options.settings = smallSettings(15);
  options.nice_increment = 5;
  options.record_best = [&](std::span<const double> genome) {
    ++recordings;
    auto trajectory = std::make_shared<sim::Trajectory>();
    trajectory->frames.resize(1);
    trajectory->frames[0].time = genome[0];
    return std::shared_ptr<const sim::Trajectory>(trajectory);
  };
  EvolutionRunner runner(problem, options);
  runner.start();
  runner.wait();
  auto snapshot = runner.snapshot();
  ASSERT_NE(snapshot->best_trajectory, nullptr);
  EXPECT_EQ(snapshot->best_trajectory->frames[0].time, snapshot->best_genome[0]);
  int changes = 1;
  for (std::size_t i = 1; i < snapshot->history->best_genome.size(); ++i)
    changes += snapshot->history->best_genome[i] != snapshot->history->best_genome[i - 1];
  EXPECT_EQ(recordings, changes);
}

// Remembers the niceness of every thread that evaluated.
class NicenessProbe : public ga::Problem {
 public:
  std::size_t dimension() const override { return 2; }
  std::unique_ptr<ga::ProblemContext> makeContext() const override { return std::make_unique<Context>(*this); }
  mutable std::atomic<int> lowest{1000};
  mutable std::atomic<int> highest{-1000};

 private:
  class Context : public ga::ProblemContext {
   public:
    explicit Context(const NicenessProbe& probe) : probe_(probe) {}
    ga::FitnessResult evaluate(std::span<const double> genome) override {
      const int nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
      int seen = probe_.lowest.load();
      while (nice < seen && !probe_.lowest.compare_exchange_weak(seen, nice)) {
      }
      seen = probe_.highest.load();
      while (nice > seen && !probe_.highest.compare_exchange_weak(seen, nice)) {
      }
      return {ga::sphereFunction(genome), {}};
    }

   private:
    const NicenessProbe& probe_;
  };
};

TEST(EvolutionRunner, EvaluatesOnThreadsNicerThanTheCaller) {
  const int caller = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
  if (caller + 5 > 19) GTEST_SKIP() << "already at the lowest priority";
  NicenessProbe probe;
  RunnerOptions options;
  options.settings = smallSettings(3);
  options.threads = 2;
  options.nice_increment = 5;
  EvolutionRunner runner(probe, options);
  runner.start();
  runner.wait();
  EXPECT_EQ(probe.lowest.load(), caller + 5);  // every worker, the runner thread included
  EXPECT_EQ(probe.highest.load(), caller + 5);
  EXPECT_EQ(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())), caller);  // the UI thread keeps its priority
}

}  // namespace
}  // namespace gac::evolution
