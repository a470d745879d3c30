// Each operator against its formula (thesis eqs. 3.4-3.7, section 3.3.1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/ga/breeding.hpp"
#include "core/ga/crossover.hpp"
#include "core/ga/mutation_probability.hpp"
#include "core/ga/selection.hpp"

namespace gac::ga {
namespace {

Individual makeIndividual(std::vector<double> genome, double fitness) {
  Individual individual;
  individual.genome = std::move(genome);
  individual.result.fitness = fitness;
  return individual;
}

TEST(Crossover, GeneIsTheWeightedMeanOfEquation34) {
  EXPECT_DOUBLE_EQ(crossGene(0.2, 0.8, 0.25), 0.2 * 0.25 + 0.8 * 0.75);
  EXPECT_DOUBLE_EQ(crossGene(0.2, 0.8, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(crossGene(0.2, 0.8, 0.0), 0.8);
}

TEST(Crossover, FitnessProportionedWeightFavoursTheLowerFitness) {
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(1.0, 3.0), 0.75);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(3.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(2.0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(0.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(0.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(1.0, INFINITY), 1.0);
  EXPECT_DOUBLE_EQ(fitnessProportionedWeight(INFINITY, 1.0), 0.0);
}

TEST(Crossover, FitnessProportionedChildLiesNearerTheBetterParent) {
  const Individual better = makeIndividual({0.1, 0.9, 0.5}, 1.0);
  const Individual worse = makeIndividual({0.9, 0.1, 0.0}, 4.0);
  for (const auto& [first, second] : {std::pair{&better, &worse}, std::pair{&worse, &better}}) {
    RandomStream random(1, 1, 1, RandomPurpose::Breeding);
    const auto child =
        breedGenome(*first, *second, CrossoverMethod::FitnessProportioned, 0.0, 0.1, random);
    for (std::size_t i = 0; i < child.size(); ++i) {
      // w_better = 4 / 5 exactly.
      EXPECT_NEAR(child[i], 0.8 * better.genome[i] + 0.2 * worse.genome[i], 1e-15);
      EXPECT_LT(std::abs(child[i] - better.genome[i]), std::abs(child[i] - worse.genome[i]));
    }
  }
}

/// For a crossed child, the weight of parent 1 in gene i.
std::vector<double> weightsOf(const std::vector<double>& child, const Individual& p1,
                              const Individual& p2) {
  std::vector<double> weights;
  for (std::size_t i = 0; i < child.size(); ++i)
    weights.push_back((child[i] - p2.genome[i]) / (p1.genome[i] - p2.genome[i]));
  return weights;
}

TEST(Crossover, BlendUsesOneWeightPerChildLinearOnePerGene) {
  const Individual p1 = makeIndividual({0.0, 0.1, 0.2, 0.3, 0.4, 0.5}, 1.0);
  const Individual p2 = makeIndividual({1.0, 0.9, 0.8, 0.7, 0.6, 1.0}, 2.0);
  RandomStream blend_random(5, 2, 3, RandomPurpose::Breeding);
  const auto blend = weightsOf(breedGenome(p1, p2, CrossoverMethod::Blend, 0.0, 0.1, blend_random), p1, p2);
  for (double weight : blend) EXPECT_NEAR(weight, blend.front(), 1e-12);
  // The blend weight is the stream's first draw.
  RandomStream replay(5, 2, 3, RandomPurpose::Breeding);
  EXPECT_NEAR(blend.front(), replay.uniform01(), 1e-12);

  RandomStream linear_random(5, 2, 3, RandomPurpose::Breeding);
  const auto linear = weightsOf(breedGenome(p1, p2, CrossoverMethod::Linear, 0.0, 0.1, linear_random), p1, p2);
  // Replay the documented draw order: blend weight, then per gene r and the gene's weight.
  RandomStream expected(5, 2, 3, RandomPurpose::Breeding);
  expected.uniform01();
  for (double weight : linear) {
    expected.uniform01();
    EXPECT_NEAR(weight, expected.uniform01(), 1e-12);
  }
  EXPECT_GT(std::abs(linear[0] - linear[1]) + std::abs(linear[1] - linear[2]), 1e-3);
}

TEST(Mutation, MutatedGeneIsParentOnePlusOffsetKeptInUnitInterval) {
  EXPECT_DOUBLE_EQ(mutateGene(0.5, 0.05), 0.55);
  EXPECT_DOUBLE_EQ(mutateGene(0.98, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(mutateGene(0.02, -0.05), 0.0);

  const Individual p1 = makeIndividual(std::vector<double>(200, 0.5), 1.0);
  const Individual p2 = makeIndividual(std::vector<double>(200, 0.9), 2.0);
  RandomStream random(3, 1, 1, RandomPurpose::Breeding);
  const auto child = breedGenome(p1, p2, CrossoverMethod::Linear, 1.0, 0.1, random);
  double largest = 0;
  for (double gene : child) {
    EXPECT_LE(std::abs(gene - 0.5), 0.1);
    largest = std::max(largest, std::abs(gene - 0.5));
  }
  EXPECT_GT(largest, 0.09);  // offsets span the range
}

TEST(Mutation, GeneByGeneChoiceFollowsTheProbability) {
  // Parent 2 at 1 and parent 1 at 0 with range 0: a mutated gene stays exactly 0, a
  // crossed one is (1 - r) > 0 almost surely.
  const Individual p1 = makeIndividual(std::vector<double>(10000, 0.0), 1.0);
  const Individual p2 = makeIndividual(std::vector<double>(10000, 1.0), 2.0);
  RandomStream random(9, 1, 1, RandomPurpose::Breeding);
  const auto child = breedGenome(p1, p2, CrossoverMethod::Linear, 0.3, 0.0, random);
  const auto mutated = std::count(child.begin(), child.end(), 0.0);
  EXPECT_NEAR(static_cast<double>(mutated) / 10000.0, 0.3, 0.02);
}

TEST(DynamicMutation, MatchesEquation37WithFigure32Settings) {
  // Figure 3.2: Mp = 0.4, mp = 0, RF = 4, G_T = 100.
  auto p = [](double phi, int generation) {
    return dynamicMutationProbability(0.4, 0.0, phi, 4.0, generation, 100);
  };
  EXPECT_NEAR(p(1.0, 50), 0.4 * (1.0 - std::exp(-0.5)), 1e-15);   // 0.15739
  EXPECT_NEAR(p(4.0, 100), 0.4 * (1.0 - std::exp(-1.0)), 1e-15);  // 0.25285
  EXPECT_NEAR(p(0.5, 25), 0.4 * (1.0 - std::exp(-0.5)), 1e-15);
  EXPECT_NEAR(p(0.1, 100), 0.4 * (1.0 - std::exp(-0.025)), 1e-15);
  EXPECT_NEAR(p(1.0, 50), 0.157387736, 1e-9);
  EXPECT_DOUBLE_EQ(p(0.0, 50), 0.0);       // a perfect best: no mutation (mp)
  EXPECT_DOUBLE_EQ(p(1.0, 0), 0.4);        // the limit at G_i = 0
  EXPECT_NEAR(p(100.0, 10), 0.4, 1e-12);   // a bad best keeps p near Mp
  // The curves fall with the generation and rise with the best valuation.
  for (int g = 10; g < 100; g += 10) EXPECT_GT(p(1.0, g), p(1.0, g + 10));
  for (double phi = 0.25; phi < 4.0; phi *= 2) EXPECT_LT(p(phi, 60), p(phi * 2, 60));
}

TEST(DynamicMutation, MinimumShiftsTheCurve) {
  EXPECT_NEAR(dynamicMutationProbability(0.4, 0.1, 1.0, 4.0, 50, 100),
              0.3 * (1.0 - std::exp(-0.5)) + 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(dynamicMutationProbability(0.4, 0.1, 0.0, 4.0, 50, 100), 0.1);
}

TEST(DynamicMutation, SettingsChooseStaticOrDynamic) {
  GaSettings settings;
  settings.mutation_mode = MutationMode::Static;
  settings.mutation_probability = 0.3;
  EXPECT_DOUBLE_EQ(mutationProbability(settings, 1.0, 50), 0.3);
  settings.mutation_mode = MutationMode::Dynamic;
  settings.number_of_generations = 100;
  EXPECT_NEAR(mutationProbability(settings, 1.0, 50), 0.4 * (1.0 - std::exp(-0.5)), 1e-15);
}

TEST(Roulette, RankProbabilitiesFollowLinearRanking) {
  const std::size_t m = 5;
  double sum = 0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    EXPECT_DOUBLE_EQ(rouletteProbability(rank, m), 2.0 * double(m - rank) / double(m * (m + 1)));
    sum += rouletteProbability(rank, m);
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(rouletteProbability(0, 5), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(rouletteProbability(4, 5), 1.0 / 15.0);
}

TEST(Roulette, SpinsHitEachRankWithItsProbability) {
  RandomStream random(11, 1, 1, RandomPurpose::Selection);
  const int draws = 150000;
  std::vector<int> counts(5);
  for (int i = 0; i < draws; ++i) ++counts[spinRoulette(5, random)];
  for (std::size_t rank = 0; rank < 5; ++rank)
    EXPECT_NEAR(counts[rank] / double(draws), rouletteProbability(rank, 5), 0.005) << rank;
}

Population populationOf(std::vector<std::vector<double>> genomes) {
  Population population;
  population.generation = 1;
  double fitness = 0;
  for (auto& genome : genomes) population.individuals.push_back(makeIndividual(std::move(genome), fitness++));
  return population;
}

TEST(CategorySelection, EliteDropsMembersTooSimilarToABetterOne) {
  // RMS distances: #1 is 0.005 from #0 (too similar at threshold 0.01), #3 is 0.005 from #2.
  const Population population = populationOf({{0.5, 0.5}, {0.505, 0.495}, {0.8, 0.8},
                                              {0.805, 0.795}, {0.1, 0.1}, {0.3, 0.9}});
  EXPECT_EQ(selectDiverseElite(population, 3, 0.01), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(selectDiverseElite(population, 3, 0.0), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(selectDiverseElite(population, 10, 0.01), (std::vector<std::size_t>{0, 2, 4, 5}));
  EXPECT_NEAR(genomeDistance({0.5, 0.5}, {0.505, 0.495}), 0.005, 1e-12);
}

TEST(CategorySelection, FirstParentFromTheEliteSecondFromEverybody) {
  const std::vector<std::size_t> elite{0, 2, 4};
  RandomStream random(4, 1, 1, RandomPurpose::Selection);
  std::vector<int> first(10), second(10);
  for (int i = 0; i < 30000; ++i) {
    const ParentPair pair = selectByCategory(elite, 10, random);
    ++first[pair.first];
    ++second[pair.second];
  }
  for (std::size_t i = 0; i < 10; ++i) {
    const bool in_elite = i == 0 || i == 2 || i == 4;
    EXPECT_NEAR(first[i], in_elite ? 10000 : 0, in_elite ? 400 : 0) << i;
    EXPECT_NEAR(second[i], 3000, 250) << i;
  }
}

TEST(PopulationStats, DiversityIsTheMeanPerGeneStandardDeviation) {
  const Population population = populationOf({{0.0, 0.5}, {1.0, 0.5}});
  EXPECT_DOUBLE_EQ(diversity(population), (0.5 + 0.0) / 2.0);
  EXPECT_DOUBLE_EQ(meanFitness(population), 0.5);
}

TEST(PopulationStats, SortIsStableAndPutsNanLast) {
  Population population = populationOf({{0.1}, {0.2}, {0.3}, {0.4}});
  population.individuals[0].result.fitness = NAN;
  population.individuals[1].result.fitness = 2.0;
  population.individuals[2].result.fitness = 1.0;
  population.individuals[3].result.fitness = 2.0;
  sortBestFirst(population);
  EXPECT_EQ(population.individuals[0].genome[0], 0.3);
  EXPECT_EQ(population.individuals[1].genome[0], 0.2);
  EXPECT_EQ(population.individuals[2].genome[0], 0.4);
  EXPECT_TRUE(std::isnan(population.individuals[3].result.fitness));
}

}  // namespace
}  // namespace gac::ga
