// GA overhead per generation: one step() of a population with a near-free problem, so the
// time is the algorithm's own (selection, breeding, sorting, statistics, pool dispatch),
// to compare with evaluation costs (~119 ms per 5-s humanoid evaluation, TOOLCHAIN.md);
// and the same for CMA-ES (sampling, update, eigendecomposition every few generations).
//   build/bin/ga_bench --benchmark_filter=Step

#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/ga/cmaes_optimiser.hpp"
#include "core/ga/genetic_algorithm.hpp"
#include "core/io/generation_file.hpp"

namespace {

using namespace gac;

/// Costs almost nothing to evaluate, but still orders the population.
class NearFreeProblem : public ga::Problem {
 public:
  explicit NearFreeProblem(std::size_t dimension) : dimension_(dimension) {}
  std::size_t dimension() const override { return dimension_; }
  std::unique_ptr<ga::ProblemContext> makeContext() const override {
    return std::make_unique<Context>();
  }

 private:
  class Context : public ga::ProblemContext {
   public:
    ga::FitnessResult evaluate(std::span<const double> genome) override {
      return {genome[0] + genome[1], {}};
    }
  };
  std::size_t dimension_;
};

GaSettings benchSettings(benchmark::State& state) {
  GaSettings settings;
  settings.number_of_individuals = static_cast<int>(state.range(0));
  settings.number_of_generations = 1 << 30;
  settings.good_solution_value = -1;
  settings.selection = state.range(2) == 0 ? SelectionMethod::Roulette : SelectionMethod::Category;
  return settings;
}

/// Args: population, genes, selection (0 roulette, 1 category), threads.
void BM_GaStep(benchmark::State& state) {
  NearFreeProblem problem(static_cast<std::size_t>(state.range(1)));
  ga::GeneticAlgorithm algorithm(problem, benchSettings(state), static_cast<int>(state.range(3)));
  algorithm.initialise();
  for (auto _ : state) algorithm.step();
  state.SetItemsProcessed(state.iterations() * state.range(0));  // individuals made
}
BENCHMARK(BM_GaStep)
    ->ArgNames({"population", "genes", "category", "threads"})
    ->Args({100, 10, 0, 1})
    ->Args({100, 10, 1, 1})
    ->Args({200, 45, 0, 1})
    ->Args({200, 45, 1, 1})
    ->Args({200, 45, 1, 2})
    ->Unit(benchmark::kMicrosecond);

/// Args: genes, lambda (0 = 4 + floor(3 ln n)). Without restarts, so lambda stays.
void BM_CmaesStep(benchmark::State& state) {
  NearFreeProblem problem(static_cast<std::size_t>(state.range(0)));
  GaSettings settings;
  settings.optimiser = OptimiserKind::Cmaes;
  settings.number_of_generations = 1 << 30;
  settings.good_solution_value = -1e300;
  settings.cmaes.population = static_cast<int>(state.range(1));
  settings.cmaes.restarts = false;
  ga::CmaesOptimiser optimiser(problem, settings, 1);
  optimiser.initialise();
  for (auto _ : state) optimiser.step();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(optimiser.population().individuals.size()));
}
BENCHMARK(BM_CmaesStep)
    ->ArgNames({"genes", "lambda"})
    ->Args({45, 0})
    ->Args({45, 100})
    ->Args({200, 0})
    ->Unit(benchmark::kMicrosecond);

/// Writing the generation file (format + temp file + fsync + rename) for one generation.
void BM_GenerationFileWrite(benchmark::State& state) {
  NearFreeProblem problem(static_cast<std::size_t>(state.range(1)));
  ga::GeneticAlgorithm algorithm(problem, benchSettings(state), 1);
  algorithm.initialise();
  algorithm.step();
  const auto path = std::filesystem::temp_directory_path() / "gac_ga_bench_generation.json";
  for (auto _ : state) benchmark::DoNotOptimize(io::writeGenerationFile(path, algorithm.snapshot()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_GenerationFileWrite)
    ->ArgNames({"population", "genes", "category"})
    ->Args({200, 45, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
