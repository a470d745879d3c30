#include "core/ga/genetic_algorithm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/ga/breeding.hpp"
#include "core/ga/mutation_probability.hpp"
#include "core/ga/selection.hpp"
#include "core/model/settings_validation.hpp"
#include "core/util/random.hpp"

namespace gac::ga {

namespace {

/// round(rate * count), kept in [0, limit].
std::size_t countOf(double rate, std::size_t count, std::size_t limit) {
  const auto rounded = static_cast<std::size_t>(std::llround(rate * static_cast<double>(count)));
  return std::min(rounded, limit);
}

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(const Problem& problem, const GaSettings& settings, int thread_count)
    : problem_(problem), settings_(settings), run_(settings.seed), pool_(problem, thread_count) {
  const Diagnostics problems = validateGaSettings(settings);
  if (problems.hasErrors()) throw std::invalid_argument(problems.toString());
}

void GeneticAlgorithm::addObserver(GenerationObserver& observer) { observers_.push_back(&observer); }

void GeneticAlgorithm::initialise() {
  run_.restart();
  const auto size = static_cast<std::size_t>(
      std::llround(settings_.number_of_individuals * settings_.first_generation_factor));
  population_ = Population{};
  population_.generation = 1;
  population_.individuals.resize(std::max<std::size_t>(size, 1));
  std::vector<std::size_t> all(population_.individuals.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    population_.individuals[i].genome = randomGenome(population_.generation, i);
    all[i] = i;
  }
  evaluate(population_.individuals, all);
  finishGeneration();
}

Diagnostics GeneticAlgorithm::loadGeneration(const GenerationSnapshot& snapshot) {
  Diagnostics diagnostics = checkResumable(snapshot, OptimiserKind::Ga, problem_.dimension());
  if (diagnostics.hasErrors()) return diagnostics;
  warnOfOtherSettings(snapshot, settings_, diagnostics);
  population_ = snapshot.population;
  sortBestFirst(population_);
  run_.resume(snapshot);
  fillStats(run_.seconds_before);
  return diagnostics;
}

void GeneticAlgorithm::step() {
  if (population_.empty()) throw std::logic_error("GeneticAlgorithm::step() before initialise()");
  const Population& parents = population_;
  const std::size_t size = static_cast<std::size_t>(settings_.number_of_individuals);
  const std::size_t elite_count = countOf(settings_.selection_rate, size, parents.individuals.size());
  const std::size_t discard_count = countOf(settings_.discard_rate, size, size - elite_count);
  const int generation = parents.generation + 1;
  const double mutation_probability =
      mutationProbability(settings_, parents.best().result.fitness, parents.generation);
  const std::vector<std::size_t> elite =
      settings_.selection == SelectionMethod::Category
          ? selectDiverseElite(parents, std::max<std::size_t>(elite_count, 1),
                               settings_.elite_similarity_threshold)
          : std::vector<std::size_t>{};

  std::vector<Individual> next(size);
  std::vector<std::size_t> to_evaluate;
  to_evaluate.reserve(size);
  // Elitism: the best are copied, and re-evaluated only if a lock changed them.
  std::vector<std::size_t> locked_elites;
  for (std::size_t i = 0; i < elite_count; ++i) {
    next[i] = parents.individuals[i];
    if (applyLocks(next[i].genome)) to_evaluate.push_back(i), locked_elites.push_back(i);
  }
  for (std::size_t i = elite_count; i < size - discard_count; ++i) {
    next[i].genome = breedChild(generation, i, mutation_probability, elite);
    to_evaluate.push_back(i);
  }
  // The worst discard_rate are replaced by new random individuals.
  for (std::size_t i = size - discard_count; i < size; ++i) {
    next[i].genome = randomGenome(generation, i);
    to_evaluate.push_back(i);
  }
  evaluate(next, to_evaluate);
  // A lock never makes the run's best worse: an elite the lock made worse stays as it was
  // (the lock holds in every new individual).
  for (std::size_t i : locked_elites)
    if (parents.individuals[i].result.fitness < next[i].result.fitness) next[i] = parents.individuals[i];
  population_.individuals = std::move(next);
  population_.generation = generation;
  finishGeneration();
}

bool GeneticAlgorithm::isFinished() const {
  if (population_.empty()) return false;
  return stop_requested_ || population_.generation >= settings_.number_of_generations ||
         population_.best().result.fitness <= settings_.good_solution_value;
}

Diagnostics GeneticAlgorithm::injectGenome(std::span<const double> genome) {
  Diagnostics diagnostics = checkInjectedGenome(genome, problem_.dimension(), population_);
  if (diagnostics.hasErrors()) return diagnostics;
  std::vector<Individual> injected(1);
  injected[0].genome.assign(genome.begin(), genome.end());
  for (double& gene : injected[0].genome) gene = clampedGene(gene);
  evaluate(injected, {0});
  population_.individuals.back() = std::move(injected[0]);
  sortBestFirst(population_);
  return diagnostics;
}

void GeneticAlgorithm::lockGene(std::size_t index, double value) { run_.lockGene(index, value); }

void GeneticAlgorithm::unlockGene(std::size_t index) { run_.locked_genes.erase(index); }

std::vector<LockedGene> GeneticAlgorithm::lockedGenes() const { return lockedGeneList(run_.locked_genes); }

Diagnostics GeneticAlgorithm::updateSettings(const GaSettings& settings) {
  Diagnostics diagnostics = validateGaSettings(settings);
  if (!diagnostics.hasErrors()) {
    settings_ = settings;
    settings_.seed = run_.seed;
    settings_.optimiser = OptimiserKind::Ga;
  }
  return diagnostics;
}

GenerationSnapshot GeneticAlgorithm::snapshot() const {
  return makeSnapshot(problem_, settings_, run_.seed, population_, run_.evaluations, stats_.seconds, run_.locked_genes);
}

std::vector<double> GeneticAlgorithm::randomGenome(int generation, std::size_t individual) const {
  RandomStream random(run_.seed, static_cast<std::uint64_t>(generation), individual, RandomPurpose::RandomGenome);
  std::vector<double> genome(problem_.dimension());
  for (double& gene : genome) gene = random.uniform01();
  applyLocks(genome);
  return genome;
}

std::vector<double> GeneticAlgorithm::breedChild(int generation, std::size_t child,
                                                 double mutation_probability,
                                                 const std::vector<std::size_t>& elite) const {
  const auto& parents = population_.individuals;
  RandomStream selection_random(run_.seed, static_cast<std::uint64_t>(generation), child, RandomPurpose::Selection);
  const ParentPair pair = settings_.selection == SelectionMethod::Category
                              ? selectByCategory(elite, parents.size(), selection_random)
                              : selectByRoulette(parents.size(), selection_random);

  RandomStream random(run_.seed, static_cast<std::uint64_t>(generation), child, RandomPurpose::Breeding);
  std::vector<double> genome = breedGenome(parents[pair.first], parents[pair.second],
                                           settings_.crossover, mutation_probability,
                                           settings_.mutation_range, random);
  applyLocks(genome);
  return genome;
}

bool GeneticAlgorithm::applyLocks(std::vector<double>& genome) const {
  bool changed = false;
  for (const auto& [index, value] : run_.locked_genes) {
    if (index >= genome.size() || genome[index] == value) continue;
    genome[index] = value;
    changed = true;
  }
  return changed;
}

void GeneticAlgorithm::evaluate(std::vector<Individual>& individuals,
                                const std::vector<std::size_t>& which) {
  std::vector<const std::vector<double>*> genomes;
  genomes.reserve(which.size());
  for (std::size_t index : which) genomes.push_back(&individuals[index].genome);
  std::vector<FitnessResult> results = pool_.evaluate(genomes);
  for (std::size_t k = 0; k < which.size(); ++k) individuals[which[k]].result = std::move(results[k]);
  run_.evaluations += which.size();
}

void GeneticAlgorithm::finishGeneration() {
  sortBestFirst(population_);
  fillStats(run_.elapsedSeconds());
  for (GenerationObserver* observer : observers_) observer->onGeneration(stats_, population_);
}

void GeneticAlgorithm::fillStats(double seconds) {
  stats_ = generationStats(population_, population_.best().result.fitness, run_.evaluations);
  stats_.mutation_probability = mutationProbability(settings_, stats_.best, population_.generation);
  stats_.seconds = seconds;
}

}  // namespace gac::ga
