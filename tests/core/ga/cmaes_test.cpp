// CMA-ES (core/ga/cmaes*.{hpp,cpp}): its parameters, the box, convergence, IPOP restarts,
// determinism whatever the thread count, resume bit for bit, locks and injection.

#include "core/ga/cmaes_optimiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/ga/analytic_problems.hpp"
#include "core/ga/cmaes.hpp"
#include "core/ga/cmaes_parameters.hpp"
#include "core/model/settings_validation.hpp"
#include "core/io/generation_file.hpp"
#include "tests/core/ga/generation_recorder.hpp"

namespace gac::ga {
namespace {

using test::kNever;

GaSettings cmaesSettings(int generations, std::uint64_t seed, double good_solution = kNever) {
  GaSettings settings;
  settings.optimiser = OptimiserKind::Cmaes;
  settings.number_of_generations = generations;
  settings.seed = seed;
  settings.good_solution_value = good_solution;
  return settings;
}

TEST(CmaesParameters, MatchTheTutorialsDefaults) {
  EXPECT_EQ(defaultCmaesPopulation(1), 4u);
  EXPECT_EQ(defaultCmaesPopulation(10), 10u);
  EXPECT_EQ(defaultCmaesPopulation(40), 15u);
  const CmaesParameters p = cmaesParameters(10, 10);
  EXPECT_EQ(p.parents, 5u);
  EXPECT_NEAR(p.mu_eff, 3.1672, 1e-4);
  double positive = 0, negative = 0;
  for (std::size_t i = 0; i < p.weights.size(); ++i) (i < p.parents ? positive : negative) += p.weights[i];
  EXPECT_NEAR(positive, 1.0, 1e-15);
  EXPECT_LT(negative, 0.0);
  for (std::size_t i = 1; i < p.weights.size(); ++i) EXPECT_LT(p.weights[i], p.weights[i - 1]);
  EXPECT_NEAR(p.c_1, 2.0 / (11.3 * 11.3 + p.mu_eff), 1e-15);
  EXPECT_NEAR(p.c_sigma, (p.mu_eff + 2) / (10 + p.mu_eff + 5), 1e-15);
  EXPECT_NEAR(p.chi_n, std::sqrt(10.0) * (1 - 1 / 40.0 + 1 / 2100.0), 1e-15);
}

TEST(Cmaes, MirroringFoldsIntoTheBox) {
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(0.25), 0.25);
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(1.25), 0.75);
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(-0.25), 0.25);
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(2.25), 0.25);
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(-1.75), 0.25);
  EXPECT_DOUBLE_EQ(mirrorIntoUnitInterval(1.0), 1.0);
}

TEST(Cmaes, SamplesStayInTheBoxAndRepairedStepsAreCapped) {
  CmaesSettings settings;
  settings.initial_step_size = 1.0;  // most samples leave the box
  Cmaes search(5, settings, 7);
  search.beginRestart(0, 50);
  const auto samples = search.ask(1, {});
  ASSERT_EQ(samples.size(), 50u);
  const double cap = std::sqrt(5.0) + 10.0 / 7.0;
  for (const CmaesSample& sample : samples) {
    double squared = 0;
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_GE(sample.point[i], 0.0);
      EXPECT_LE(sample.point[i], 1.0);
      squared += sample.step[i] * sample.step[i];  // C = I
    }
    EXPECT_LE(std::sqrt(squared), cap * (1 + 1e-12));
  }
}

TEST(Cmaes, SphereConvergesToTheOptimum) {
  for (std::uint64_t seed : {1, 2, 3}) {
    AnalyticProblem sphere(sphereFunction, 10);
    CmaesOptimiser optimiser(sphere, cmaesSettings(1000, seed, 1e-8), 1);
    optimiser.run();
    EXPECT_LE(optimiser.best().result.fitness, 1e-8) << seed;
    // pycma needs a median of 1550 evaluations here (bench/cmaes_reference.py).
    EXPECT_LT(optimiser.stats().evaluations, 2500u) << seed;
    for (double gene : optimiser.best().genome) EXPECT_NEAR(gene, 0.5, 1e-4);
  }
}

TEST(Cmaes, BestNeverGetsWorseAndSigmaIsReported) {
  AnalyticProblem rosenbrock(rosenbrockFunction, 6);
  CmaesOptimiser optimiser(rosenbrock, cmaesSettings(150, 4), 2);
  test::GenerationRecorder recorder;
  optimiser.addObserver(recorder);
  optimiser.run();
  ASSERT_EQ(recorder.history.size(), 150u);
  for (std::size_t g = 1; g < recorder.history.size(); ++g) {
    EXPECT_LE(recorder.history[g].best, recorder.history[g - 1].best);
    EXPECT_GT(recorder.history[g].sigma, 0.0);
    EXPECT_EQ(recorder.history[g].mutation_probability, 0.0);
  }
  EXPECT_EQ(recorder.populations.front().individuals.size(), defaultCmaesPopulation(6));
  EXPECT_LT(recorder.history.back().best, 1e-3 * recorder.history.front().best);
}

TEST(Cmaes, SameSeedSameBitsWithOneAndThreeThreads) {
  AnalyticProblem rastrigin(rastriginFunction, 8);
  CmaesOptimiser one(rastrigin, cmaesSettings(120, 11), 1);
  CmaesOptimiser three(rastrigin, cmaesSettings(120, 11), 3);
  one.run();
  three.run();
  EXPECT_EQ(populationHash(one.population()), populationHash(three.population()));
  EXPECT_EQ(one.snapshot().cmaes, three.snapshot().cmaes);
  GenerationSnapshot one_file = one.snapshot(), three_file = three.snapshot();
  one_file.seconds = three_file.seconds = 0;  // wall-clock time is the only difference
  EXPECT_EQ(io::formatGenerationFile(one_file), io::formatGenerationFile(three_file));
  CmaesOptimiser other_seed(rastrigin, cmaesSettings(120, 12), 1);
  other_seed.run();
  EXPECT_NE(populationHash(one.population()), populationHash(other_seed.population()));
}

TEST(Cmaes, StallingRestartsWithTwiceThePopulation) {
  // Rastrigin's local minima stall a small population quickly.
  AnalyticProblem rastrigin(rastriginFunction, 4);
  GaSettings settings = cmaesSettings(1500, 5);
  CmaesOptimiser optimiser(rastrigin, settings, 1);
  test::GenerationRecorder recorder;
  optimiser.addObserver(recorder);
  optimiser.run();
  ASSERT_GE(optimiser.searchState().restart, 2);
  const std::size_t first = defaultCmaesPopulation(4);
  for (std::size_t g = 0; g < recorder.history.size(); ++g) {
    const int restart = recorder.history[g].restart;
    EXPECT_EQ(recorder.populations[g].individuals.size(), first << restart) << g;
    if (g > 0) {
      EXPECT_GE(restart, recorder.history[g - 1].restart);
    }
  }
  EXPECT_FALSE(optimiser.searchState().last_restart_reason.empty());
}

TEST(Cmaes, WithoutRestartsAStalledSearchEndsTheRun) {
  AnalyticProblem rastrigin(rastriginFunction, 4);
  GaSettings settings = cmaesSettings(100000, 5);
  settings.cmaes.restarts = false;
  CmaesOptimiser optimiser(rastrigin, settings, 1);
  optimiser.run();
  EXPECT_TRUE(optimiser.searchState().converged);
  EXPECT_EQ(optimiser.searchState().restart, 0);
  EXPECT_LT(optimiser.population().generation, 100000);
}

TEST(Cmaes, ResumeAfterAStopGivesTheSameBitsAsAnUnbrokenRun) {
  // Long enough to cross IPOP restarts, which the generation file must carry too.
  AnalyticProblem rastrigin(rastriginFunction, 4);
  CmaesOptimiser unbroken(rastrigin, cmaesSettings(700, 5), 2);
  unbroken.run();
  ASSERT_GE(unbroken.searchState().restart, 1);
  ASSERT_GT(unbroken.population().generation, 333);

  CmaesOptimiser first(rastrigin, cmaesSettings(700, 5), 1);
  first.initialise();
  while (first.population().generation < 333) first.step();
  // Through the generation file's text, as `--resume` reads it.
  const std::string file = io::formatGenerationFile(first.snapshot());
  auto parsed = io::parseGenerationFile(file, "generation");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.value().cmaes, first.snapshot().cmaes);

  CmaesOptimiser resumed(rastrigin, cmaesSettings(700, 5), 3);
  const Diagnostics loaded = resumed.loadGeneration(parsed.value());
  ASSERT_FALSE(loaded.hasErrors()) << loaded.toString();
  EXPECT_TRUE(loaded.items().empty()) << loaded.toString();
  resumed.run();
  EXPECT_EQ(resumed.population().generation, unbroken.population().generation);
  EXPECT_EQ(populationHash(resumed.population()), populationHash(unbroken.population()));
  EXPECT_EQ(resumed.snapshot().cmaes, unbroken.snapshot().cmaes);
  EXPECT_EQ(resumed.stats().evaluations, unbroken.stats().evaluations);
}

TEST(Cmaes, AGaGenerationDoesNotResumeCmaesNorTheOtherWayRound) {
  AnalyticProblem sphere(sphereFunction, 3);
  CmaesOptimiser cmaes(sphere, cmaesSettings(5, 1), 1);
  cmaes.run();
  GaSettings ga_settings;
  ga_settings.number_of_individuals = 10;
  auto ga = makeOptimiser(sphere, ga_settings, 1);
  EXPECT_TRUE(ga->loadGeneration(cmaes.snapshot()).hasErrors());
  ga->run();
  CmaesOptimiser other(sphere, cmaesSettings(5, 1), 1);
  EXPECT_TRUE(other.loadGeneration(ga->snapshot()).hasErrors());
}

TEST(Cmaes, LockedGenesAreFixedInEveryEvaluatedGenome) {
  AnalyticProblem sphere(sphereFunction, 6);
  CmaesOptimiser optimiser(sphere, cmaesSettings(40, 3), 2);
  optimiser.initialise();
  optimiser.lockGene(2, 0.8);
  optimiser.lockGene(4, 1.7);  // clamped to 1
  test::GenerationRecorder recorder;
  optimiser.addObserver(recorder);
  optimiser.run();
  for (const Population& population : recorder.populations)
    for (const Individual& individual : population.individuals) {
      EXPECT_EQ(individual.genome[2], 0.8);
      EXPECT_EQ(individual.genome[4], 1.0);
    }
  // The free genes still converge.
  EXPECT_NEAR(optimiser.best().genome[0], 0.5, 0.05);
  optimiser.unlockGene(2);
  EXPECT_EQ(optimiser.lockedGenes().size(), 1u);
}

TEST(Cmaes, AnInjectedGenomeIsInTheNextSample) {
  AnalyticProblem sphere(sphereFunction, 5);
  CmaesOptimiser optimiser(sphere, cmaesSettings(20, 3), 1);
  EXPECT_TRUE(optimiser.injectGenome(std::vector<double>(5, 0.5)).hasErrors());  // no population yet
  optimiser.initialise();
  EXPECT_TRUE(optimiser.injectGenome(std::vector<double>(4, 0.5)).hasErrors());  // wrong length
  const std::vector<double> optimum(5, 0.5);
  ASSERT_FALSE(optimiser.injectGenome(optimum).hasErrors());
  optimiser.step();
  EXPECT_EQ(optimiser.population().best().genome, optimum);
  EXPECT_EQ(optimiser.best().result.fitness, 0.0);
  EXPECT_TRUE(optimiser.isFinished() == false);
  optimiser.step();  // used once only
  EXPECT_NE(optimiser.population().best().genome, optimum);
}

TEST(Cmaes, StopsAtTheGoodSolutionValueAndTheGenerationCount) {
  AnalyticProblem sphere(sphereFunction, 4);
  CmaesOptimiser good(sphere, cmaesSettings(10000, 1, 1e-3), 1);
  good.run();
  EXPECT_LE(good.stats().best, 1e-3);
  EXPECT_LT(good.population().generation, 10000);
  CmaesOptimiser short_run(sphere, cmaesSettings(7, 1), 1);
  short_run.run();
  EXPECT_EQ(short_run.population().generation, 7);
}

TEST(Cmaes, SettingsAreValidated) {
  GaSettings settings = cmaesSettings(10, 1);
  settings.cmaes.population = 1;
  settings.cmaes.initial_step_size = 0.0;
  settings.cmaes.max_restarts = -1;
  const Diagnostics problems = validateGaSettings(settings);
  EXPECT_EQ(problems.errorCount(), 3u) << problems.toString();
  EXPECT_NE(problems.toString().find("/evolution/cmaes/initial_step_size"), std::string::npos) << problems.toString();
  AnalyticProblem sphere(sphereFunction, 4);
  EXPECT_THROW(CmaesOptimiser(sphere, settings, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gac::ga
