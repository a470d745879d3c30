#include "core/ga/cmaes_optimiser.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/model/settings_validation.hpp"

namespace gac::ga {

CmaesOptimiser::CmaesOptimiser(const Problem& problem, const GaSettings& settings, int thread_count)
    : problem_(problem),
      settings_(settings),
      run_(settings.seed),
      pool_(problem, thread_count),
      search_(problem.dimension(), settings.cmaes, settings.seed) {
  const Diagnostics problems = validateGaSettings(settings);
  if (problems.hasErrors()) throw std::invalid_argument(problems.toString());
  if (problem.dimension() == 0) throw std::invalid_argument("CMA-ES needs at least one gene");
}

std::size_t CmaesOptimiser::firstPopulation() const {
  return settings_.cmaes.population > 0 ? static_cast<std::size_t>(settings_.cmaes.population)
                                        : defaultCmaesPopulation(problem_.dimension());
}

void CmaesOptimiser::initialise() {
  run_.restart();
  search_.state() = CmaesState{};
  search_.beginRestart(0, firstPopulation());
  runGeneration(1);
}

Diagnostics CmaesOptimiser::loadGeneration(const GenerationSnapshot& snapshot) {
  const std::size_t dimension = problem_.dimension();
  Diagnostics diagnostics = checkResumable(snapshot, OptimiserKind::Cmaes, dimension);
  if (diagnostics.hasErrors()) return diagnostics;
  Cmaes restored(dimension, settings_.cmaes, snapshot.seed);
  diagnostics.append(restored.restore(*snapshot.cmaes));
  if (diagnostics.hasErrors()) return diagnostics;

  warnOfOtherSettings(snapshot, settings_, diagnostics);
  search_ = std::move(restored);
  population_ = snapshot.population;
  sortBestFirst(population_);
  run_.resume(snapshot);
  injected_.clear();
  fillStats(search_.state().restart, search_.state().sigma);
  stats_.seconds = run_.seconds_before;
  return diagnostics;
}

void CmaesOptimiser::step() {
  if (population_.empty()) throw std::logic_error("CmaesOptimiser::step() before initialise()");
  runGeneration(population_.generation + 1);
}

void CmaesOptimiser::runGeneration(int generation) {
  const std::vector<CmaesSample> samples = search_.ask(static_cast<std::uint64_t>(generation), injected_);
  injected_.clear();

  // What is evaluated: the sample with the locked genes set.
  Population next;
  next.generation = generation;
  next.individuals.resize(samples.size());
  std::vector<const std::vector<double>*> genomes;
  genomes.reserve(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    std::vector<double>& genome = next.individuals[k].genome;
    genome = samples[k].point;
    for (const auto& [index, value] : run_.locked_genes)
      if (index < genome.size()) genome[index] = value;
    genomes.push_back(&genome);
  }
  std::vector<FitnessResult> results = pool_.evaluate(genomes);
  std::vector<double> fitness(results.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    fitness[k] = results[k].fitness;
    next.individuals[k].result = std::move(results[k]);
  }
  run_.evaluations += samples.size();
  search_.tell(samples, fitness);

  population_ = std::move(next);
  sortBestFirst(population_);
  CmaesState& state = search_.state();
  const Individual& sample_best = population_.best();
  if (state.best.genome.empty() || sample_best.result.fitness < state.best.result.fitness) {
    state.best = sample_best;
    state.best_generation = generation;
  }
  const int restart = state.restart;
  const double sigma = state.sigma;
  restartIfStalled();
  fillStats(restart, sigma);
  stats_.seconds = run_.elapsedSeconds();
  for (GenerationObserver* observer : observers_) observer->onGeneration(stats_, population_);
}

void CmaesOptimiser::restartIfStalled() {
  CmaesState& state = search_.state();
  const std::string reason = search_.stallReason();
  if (reason.empty()) return;
  if (!settings_.cmaes.restarts || state.restart >= settings_.cmaes.max_restarts) {
    state.converged = true;
    state.last_restart_reason = reason;
    return;
  }
  // IPOP: the next restart samples twice as many as this one, from a new random mean.
  const int restart = state.restart + 1;
  std::size_t population = firstPopulation();
  for (int r = 0; r < restart; ++r) population *= 2;
  search_.beginRestart(restart, population);
  search_.state().last_restart_reason = reason;
}

void CmaesOptimiser::fillStats(int restart, double sigma) {
  stats_ = generationStats(population_, best().result.fitness, run_.evaluations);
  stats_.sigma = sigma;
  stats_.restart = restart;
}

const Individual& CmaesOptimiser::best() const {
  const CmaesState& state = search_.state();
  if (state.best.genome.empty()) return population_.best();
  return state.best;
}

bool CmaesOptimiser::isFinished() const {
  if (population_.empty()) return false;
  return stop_requested_ || population_.generation >= settings_.number_of_generations ||
         best().result.fitness <= settings_.good_solution_value || search_.state().converged;
}

Diagnostics CmaesOptimiser::injectGenome(std::span<const double> genome) {
  Diagnostics diagnostics = checkInjectedGenome(genome, problem_.dimension(), population_);
  if (diagnostics.hasErrors()) return diagnostics;
  std::vector<double> clamped(genome.begin(), genome.end());
  for (double& gene : clamped) gene = clampedGene(gene);
  injected_.push_back(std::move(clamped));
  return diagnostics;
}

void CmaesOptimiser::lockGene(std::size_t index, double value) { run_.lockGene(index, value); }

std::vector<LockedGene> CmaesOptimiser::lockedGenes() const { return lockedGeneList(run_.locked_genes); }

Diagnostics CmaesOptimiser::updateSettings(const GaSettings& settings) {
  Diagnostics diagnostics = validateGaSettings(settings);
  if (diagnostics.hasErrors()) return diagnostics;
  settings_ = settings;
  settings_.seed = run_.seed;
  settings_.optimiser = OptimiserKind::Cmaes;
  search_.setSettings(settings_.cmaes);
  // A search that had run its course goes on if restarts are allowed again.
  if (search_.state().converged && settings_.cmaes.restarts && search_.state().restart < settings_.cmaes.max_restarts) {
    search_.state().converged = false;
    restartIfStalled();
  }
  return diagnostics;
}

GenerationSnapshot CmaesOptimiser::snapshot() const {
  GenerationSnapshot snapshot =
      makeSnapshot(problem_, settings_, run_.seed, population_, run_.evaluations, stats_.seconds, run_.locked_genes);
  snapshot.cmaes = search_.state();
  return snapshot;
}

}  // namespace gac::ga
