#include "core/ga/genetic_algorithm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "core/ga/analytic_problems.hpp"
#include "core/ga/mutation_probability.hpp"
#include "tests/core/ga/generation_recorder.hpp"

namespace gac::ga {
namespace {

using test::kNever;

GaSettings sphereSettings(int individuals, int generations, std::uint64_t seed) {
  GaSettings settings;
  settings.number_of_individuals = individuals;
  settings.number_of_generations = generations;
  settings.seed = seed;
  settings.good_solution_value = kNever;
  return settings;
}

using Combination = std::tuple<SelectionMethod, CrossoverMethod, MutationMode>;

class EveryCombination : public testing::TestWithParam<Combination> {};

TEST_P(EveryCombination, SolvesSphere10In150GenerationsOf100) {
  const auto [selection, crossover, mutation] = GetParam();
  AnalyticProblem sphere(sphereFunction, 10);
  GaSettings settings = sphereSettings(100, 150, 2024);
  settings.selection = selection;
  settings.crossover = crossover;
  settings.mutation_mode = mutation;
  GeneticAlgorithm algorithm(sphere, settings, 2);
  algorithm.run();
  EXPECT_EQ(algorithm.population().generation, 150);
  EXPECT_LT(algorithm.population().best().result.fitness, 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Operators, EveryCombination,
    testing::Combine(testing::Values(SelectionMethod::Roulette, SelectionMethod::Category),
                     testing::Values(CrossoverMethod::Linear, CrossoverMethod::Blend,
                                     CrossoverMethod::FitnessProportioned),
                     testing::Values(MutationMode::Static, MutationMode::Dynamic)));

TEST(GeneticAlgorithm, Rastrigin45ImprovesSteadily) {
  // Rastrigin's many local minima need a gentle mutation: about one gene per child (1/n).
  AnalyticProblem rastrigin(rastriginFunction, 45);
  GaSettings settings = sphereSettings(100, 200, 7);
  settings.selection = SelectionMethod::Roulette;
  settings.mutation_mode = MutationMode::Static;
  settings.mutation_probability = 0.02;
  GeneticAlgorithm algorithm(rastrigin, settings, 2);
  test::GenerationRecorder recorder;
  algorithm.addObserver(recorder);
  algorithm.run();
  ASSERT_EQ(recorder.history.size(), 200U);
  // Elitism: the best never gets worse; and every 50 generations it gets better.
  for (std::size_t g = 1; g < recorder.history.size(); ++g)
    EXPECT_LE(recorder.history[g].best, recorder.history[g - 1].best);
  for (std::size_t g = 49; g < recorder.history.size(); g += 50)
    EXPECT_LT(recorder.history[g].best, recorder.history[g - 49].best) << g;
  EXPECT_LT(recorder.history.back().best, 0.05 * recorder.history.front().best);
}

TEST(GeneticAlgorithm, SameSeedSamePopulationWhateverTheThreadCount) {
  AnalyticProblem rastrigin(rastriginFunction, 20);
  for (SelectionMethod selection : {SelectionMethod::Roulette, SelectionMethod::Category}) {
    GaSettings settings = sphereSettings(60, 30, 99);
    settings.selection = selection;
    std::vector<std::uint64_t> hashes;
    for (int threads : {1, 2, 8}) {
      GeneticAlgorithm algorithm(rastrigin, settings, threads);
      algorithm.run();
      hashes.push_back(populationHash(algorithm.population()));
    }
    EXPECT_EQ(hashes[0], hashes[1]);
    EXPECT_EQ(hashes[0], hashes[2]);
  }
}

TEST(GeneticAlgorithm, DifferentSeedsGiveDifferentRuns) {
  AnalyticProblem sphere(sphereFunction, 10);
  GeneticAlgorithm a(sphere, sphereSettings(40, 5, 1), 1);
  GeneticAlgorithm b(sphere, sphereSettings(40, 5, 2), 1);
  a.run();
  b.run();
  EXPECT_NE(populationHash(a.population()), populationHash(b.population()));
}

TEST(GeneticAlgorithm, StopAndResumeFromASnapshotEqualsAnUnbrokenRun) {
  AnalyticProblem rastrigin(rastriginFunction, 12);
  for (CrossoverMethod crossover : {CrossoverMethod::Linear, CrossoverMethod::FitnessProportioned}) {
    GaSettings settings = sphereSettings(50, 40, 5);
    settings.crossover = crossover;
    GeneticAlgorithm unbroken(rastrigin, settings, 2);
    unbroken.run();

    GeneticAlgorithm first(rastrigin, settings, 1);
    first.initialise();
    first.lockGene(3, 0.5);
    first.unlockGene(3);
    while (first.population().generation < 17) first.step();
    const GenerationSnapshot snapshot = first.snapshot();

    GeneticAlgorithm resumed(rastrigin, settings, 8);
    const Diagnostics loaded = resumed.loadGeneration(snapshot);
    EXPECT_TRUE(loaded.items().empty()) << loaded.toString();
    resumed.run();
    EXPECT_EQ(resumed.population(), unbroken.population());
    EXPECT_EQ(resumed.stats().evaluations, unbroken.stats().evaluations);
  }
}

TEST(GeneticAlgorithm, FirstGenerationIsLargerByTheFactor) {
  AnalyticProblem sphere(sphereFunction, 4);
  GaSettings settings = sphereSettings(30, 3, 1);
  settings.first_generation_factor = 2.5;
  settings.selection_rate = 0.1;
  settings.discard_rate = 0.2;
  GeneticAlgorithm algorithm(sphere, settings, 1);
  test::GenerationRecorder recorder;
  algorithm.addObserver(recorder);
  algorithm.run();
  std::vector<std::size_t> sizes;
  for (const Population& population : recorder.populations) sizes.push_back(population.individuals.size());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{75, 30, 30}));
  // Generation 1: 75 evaluations; then 30 - 3 elites each.
  EXPECT_EQ(recorder.history[0].evaluations, 75U);
  EXPECT_EQ(recorder.history[1].evaluations, 75U + 27U);
  EXPECT_EQ(recorder.history[2].evaluations, 75U + 54U);
  for (std::size_t g = 0; g < 3; ++g) EXPECT_EQ(recorder.history[g].generation, int(g) + 1);
}

TEST(GeneticAlgorithm, ElitesAreCopiedUnchanged) {
  AnalyticProblem sphere(sphereFunction, 6);
  GaSettings settings = sphereSettings(40, 10, 3);
  settings.selection_rate = 0.25;
  GeneticAlgorithm algorithm(sphere, settings, 1);
  algorithm.initialise();
  const Population before = algorithm.population();
  algorithm.step();
  // The ten best of before are all in the new generation.
  for (std::size_t i = 0; i < 10; ++i) {
    const auto& individuals = algorithm.population().individuals;
    EXPECT_NE(std::find(individuals.begin(), individuals.end(), before.individuals[i]),
              individuals.end()) << i;
  }
}

TEST(GeneticAlgorithm, DiscardedIndividualsAreReplacedByRandomOnes) {
  // No elitism, everything discarded: generation 2 is as random as generation 1.
  AnalyticProblem sphere(sphereFunction, 8);
  GaSettings settings = sphereSettings(200, 2, 3);
  settings.selection_rate = 0.0;
  settings.discard_rate = 1.0;
  settings.first_generation_factor = 1.0;
  GeneticAlgorithm algorithm(sphere, settings, 1);
  algorithm.run();
  EXPECT_NEAR(diversity(algorithm.population()), 1.0 / std::sqrt(12.0), 0.02);
}

TEST(GeneticAlgorithm, LockedGenesAreHeldInEveryNewIndividual) {
  AnalyticProblem sphere(sphereFunction, 5);
  GeneticAlgorithm algorithm(sphere, sphereSettings(30, 10, 8), 2);
  algorithm.initialise();
  const Population parents = algorithm.population();
  algorithm.lockGene(2, 0.75);
  algorithm.lockGene(4, 1.5);  // clamped to 1
  algorithm.step();
  for (const Individual& individual : algorithm.population().individuals) {
    EXPECT_DOUBLE_EQ(individual.result.fitness, sphereFunction(individual.genome));
    // An elite the lock would have made worse keeps its own genes; every other holds the lock.
    const bool kept_elite = std::any_of(parents.individuals.begin(), parents.individuals.end(),
                                        [&](const Individual& parent) { return parent.genome == individual.genome; });
    if (kept_elite && individual.genome[2] != 0.75) continue;
    EXPECT_EQ(individual.genome[2], 0.75);
    EXPECT_EQ(individual.genome[4], 1.0);
  }
  algorithm.unlockGene(2);
  EXPECT_EQ(algorithm.lockedGenes(), (std::vector<LockedGene>{{4, 1.0}}));
  algorithm.step();
  algorithm.step();
  bool gene_two_moved = false;
  for (const Individual& individual : algorithm.population().individuals)
    gene_two_moved |= individual.genome[2] != 0.75;
  EXPECT_TRUE(gene_two_moved);
}

TEST(GeneticAlgorithm, ALockNeverMakesTheBestWorse) {
  AnalyticProblem sphere(sphereFunction, 5);
  GeneticAlgorithm algorithm(sphere, sphereSettings(30, 10, 8), 2);
  algorithm.initialise();
  algorithm.step();
  const Individual best = algorithm.population().best();
  // The worst value for gene 0 (the sphere's minimum is at 0.5): locked elites would get worse.
  algorithm.lockGene(0, best.genome[0] < 0.5 ? 1.0 : 0.0);
  algorithm.step();
  EXPECT_LE(algorithm.population().best().result.fitness, best.result.fitness);
  EXPECT_TRUE(std::any_of(algorithm.population().individuals.begin(), algorithm.population().individuals.end(),
                          [&](const Individual& individual) { return individual.genome == best.genome; }))
      << "the best stays in the population as it was";
}

TEST(GeneticAlgorithm, InjectedGenomeReplacesTheWorst) {
  AnalyticProblem sphere(sphereFunction, 5);
  GeneticAlgorithm algorithm(sphere, sphereSettings(20, 10, 8), 1);
  algorithm.initialise();
  const std::size_t size = algorithm.population().individuals.size();
  const Individual second_worst = algorithm.population().individuals[size - 2];
  const Diagnostics injected = algorithm.injectGenome(std::vector<double>(5, 0.5));
  EXPECT_FALSE(injected.hasErrors());
  EXPECT_EQ(algorithm.population().individuals.size(), size);
  EXPECT_EQ(algorithm.population().best().genome, std::vector<double>(5, 0.5));
  EXPECT_DOUBLE_EQ(algorithm.population().best().result.fitness, 0.0);
  EXPECT_EQ(algorithm.population().individuals.back(), second_worst);

  const Diagnostics wrong = algorithm.injectGenome(std::vector<double>(4, 0.5));
  ASSERT_TRUE(wrong.hasErrors());
  EXPECT_NE(wrong.toString().find("needs 5 genes, got 4"), std::string::npos);
}

TEST(GeneticAlgorithm, UpdatedSettingsApplyFromTheNextGeneration) {
  AnalyticProblem sphere(sphereFunction, 5);
  GeneticAlgorithm algorithm(sphere, sphereSettings(20, 10, 8), 1);
  algorithm.initialise();
  GaSettings bigger = algorithm.settings();
  bigger.number_of_individuals = 35;
  bigger.seed = 12345;  // ignored: a run keeps its seed
  EXPECT_FALSE(algorithm.updateSettings(bigger).hasErrors());
  algorithm.step();
  EXPECT_EQ(algorithm.population().individuals.size(), 35U);
  EXPECT_EQ(algorithm.seed(), 8U);

  GaSettings invalid = algorithm.settings();
  invalid.selection_rate = 1.5;
  const Diagnostics rejected = algorithm.updateSettings(invalid);
  ASSERT_TRUE(rejected.hasErrors());
  EXPECT_NE(rejected.toString().find("/evolution/ga/selection_rate"), std::string::npos);
  EXPECT_DOUBLE_EQ(algorithm.settings().selection_rate, 0.1);
}

TEST(GeneticAlgorithm, StopsOnRequestAndOnAGoodSolution) {
  AnalyticProblem sphere(sphereFunction, 3);
  GeneticAlgorithm requested(sphere, sphereSettings(20, 1000, 1), 1);
  EXPECT_FALSE(requested.isFinished());
  requested.initialise();
  requested.step();
  requested.requestStop();
  requested.run();
  EXPECT_EQ(requested.population().generation, 2);

  GaSettings settings = sphereSettings(50, 1000, 1);
  settings.good_solution_value = 0.5;
  GeneticAlgorithm good(sphere, settings, 1);
  good.run();
  EXPECT_LE(good.population().best().result.fitness, 0.5);
  EXPECT_LT(good.population().generation, 1000);
}

TEST(GeneticAlgorithm, StatsDescribeTheGeneration) {
  AnalyticProblem sphere(sphereFunction, 4);
  GaSettings settings = sphereSettings(20, 5, 4);
  settings.mutation_mode = MutationMode::Dynamic;
  GeneticAlgorithm algorithm(sphere, settings, 1);
  test::GenerationRecorder recorder;
  algorithm.addObserver(recorder);
  algorithm.run();
  ASSERT_EQ(recorder.history.size(), 5U);
  const GenerationStats& last = recorder.history.back();
  const Population& population = algorithm.population();
  EXPECT_EQ(last.best, population.best().result.fitness);
  EXPECT_EQ(last.worst, population.individuals.back().result.fitness);
  EXPECT_DOUBLE_EQ(last.mean, meanFitness(population));
  EXPECT_DOUBLE_EQ(last.diversity, diversity(population));
  EXPECT_DOUBLE_EQ(last.mutation_probability,
                   dynamicMutationProbability(0.4, 0.0, last.best, 4.0, 5, 5));
  for (std::size_t g = 1; g < 5; ++g) EXPECT_GE(recorder.history[g].seconds, recorder.history[g - 1].seconds);
}

TEST(GeneticAlgorithm, RejectsInvalidSettings) {
  AnalyticProblem sphere(sphereFunction, 3);
  GaSettings settings;
  settings.number_of_individuals = 1;
  EXPECT_THROW(GeneticAlgorithm(sphere, settings, 1), std::invalid_argument);
}

TEST(GeneticAlgorithm, LoadRejectsAGenerationOfAnotherDimension) {
  AnalyticProblem sphere(sphereFunction, 3);
  AnalyticProblem other(sphereFunction, 4);
  GeneticAlgorithm source(other, sphereSettings(10, 2, 1), 1);
  source.initialise();
  GeneticAlgorithm target(sphere, sphereSettings(10, 2, 1), 1);
  const Diagnostics loaded = target.loadGeneration(source.snapshot());
  ASSERT_TRUE(loaded.hasErrors());
  EXPECT_NE(loaded.toString().find("genomes of 4 genes but the problem needs 3"), std::string::npos);
  EXPECT_TRUE(target.population().empty());
}

TEST(GeneticAlgorithm, LoadWarnsAboutOtherSettings) {
  AnalyticProblem sphere(sphereFunction, 3);
  GeneticAlgorithm source(sphere, sphereSettings(10, 2, 1), 1);
  source.initialise();
  GeneticAlgorithm target(sphere, sphereSettings(12, 2, 1), 1);
  const Diagnostics loaded = target.loadGeneration(source.snapshot());
  EXPECT_FALSE(loaded.hasErrors());
  ASSERT_EQ(loaded.items().size(), 1U);
  EXPECT_NE(loaded.toString().find("other settings"), std::string::npos);
  EXPECT_EQ(target.population(), source.population());
}

}  // namespace
}  // namespace gac::ga
