#include "core/evolution/farmed_problem.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>
#include <vector>

#include "core/ga/analytic_problems.hpp"
#include "core/ga/optimiser.hpp"

namespace gac::evolution {
namespace {

/// Remote slots that evaluate in the calling thread on contexts of their own, counting what
/// each slot did; a genome whose first gene is above `fail_above` fails remotely.
class InProcessSlots : public RemoteSlots {
 public:
  InProcessSlots(const ga::Problem& problem, std::size_t count) : evaluations(count, 0) {
    for (std::size_t i = 0; i < count; ++i) contexts_.push_back(problem.makeContext());
  }
  std::size_t count() const override { return contexts_.size(); }
  ga::FitnessResult evaluate(std::size_t slot, std::span<const double> genome) override {
    {
      std::lock_guard lock(mutex_);
      ++evaluations.at(slot);
    }
    if (genome[0] > fail_above) throw std::runtime_error("rank 1 on elsewhere: the evaluation failed");
    return contexts_[slot]->evaluate(genome);
  }
  std::vector<int> evaluations;
  double fail_above = 2.0;

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<ga::ProblemContext>> contexts_;
};

GaSettings settingsFor(OptimiserKind optimiser) {
  GaSettings settings;
  settings.optimiser = optimiser;
  settings.number_of_individuals = 40;
  settings.cmaes.population = 12;
  settings.number_of_generations = 12;
  settings.seed = 17;
  settings.good_solution_value = -1.0;  // never
  return settings;
}

std::uint64_t runHash(const ga::Problem& problem, OptimiserKind optimiser, int threads) {
  const auto algorithm = ga::makeOptimiser(problem, settingsFor(optimiser), threads);
  algorithm->run();
  return ga::populationHash(algorithm->population());
}

TEST(FarmedProblem, SpreadsEvaluationsOverRemoteSlotsWithTheSameResultAsOneThread) {
  const ga::AnalyticProblem rastrigin(ga::rastriginFunction, 12);
  for (OptimiserKind optimiser : {OptimiserKind::Ga, OptimiserKind::Cmaes}) {
    const std::uint64_t alone = runHash(rastrigin, optimiser, 1);
    // Without local threads every evaluation is remote; with them, who evaluates what
    // depends on the scheduler, and the result must not.
    for (std::size_t local : {0U, 2U}) {
      InProcessSlots remote(rastrigin, 3);
      const FarmedProblem farmed(rastrigin, local, remote);
      ASSERT_EQ(farmed.workerCount(), local + 3);
      const auto algorithm = ga::makeOptimiser(farmed, settingsFor(optimiser), static_cast<int>(farmed.workerCount()));
      algorithm->run();
      EXPECT_EQ(ga::populationHash(algorithm->population()), alone);
      int remote_evaluations = 0;
      for (int count : remote.evaluations) remote_evaluations += count;
      if (local == 0) {
        EXPECT_EQ(static_cast<std::uint64_t>(remote_evaluations), algorithm->stats().evaluations);
      }
    }
  }
}

TEST(FarmedProblem, ContextsTakeTheLowestFreeSlotLocalFirstAndGiveItBack) {
  const ga::AnalyticProblem sphere(ga::sphereFunction, 2);
  InProcessSlots remote(sphere, 2);
  const FarmedProblem farmed(sphere, 1, remote);
  const std::vector<double> genome{0.25, 0.75};
  auto local = farmed.makeContext();
  auto first_remote = farmed.makeContext();
  auto second_remote = farmed.makeContext();
  EXPECT_THROW(farmed.makeContext(), std::logic_error);
  EXPECT_EQ(local->evaluate(genome), sphere.makeContext()->evaluate(genome));
  EXPECT_EQ(remote.evaluations, (std::vector<int>{0, 0}));
  second_remote->evaluate(genome);
  EXPECT_EQ(remote.evaluations, (std::vector<int>{0, 1}));
  first_remote.reset();  // frees remote slot 0 for the next context
  auto again = farmed.makeContext();
  again->evaluate(genome);
  EXPECT_EQ(remote.evaluations, (std::vector<int>{1, 1}));
  EXPECT_EQ(farmed.dimension(), 2U);
}

TEST(FarmedProblem, ARemoteFailureFailsTheGeneration) {
  const ga::AnalyticProblem sphere(ga::sphereFunction, 3);
  InProcessSlots remote(sphere, 2);
  remote.fail_above = 0.5;  // about half of the random genomes
  const FarmedProblem farmed(sphere, 0, remote);  // every evaluation remote
  const auto algorithm = ga::makeOptimiser(farmed, settingsFor(OptimiserKind::Ga), 2);
  EXPECT_THROW(algorithm->initialise(), std::runtime_error);
}

}  // namespace
}  // namespace gac::evolution
