#include "core/ga/run_progress.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gac::ga {

void RunProgress::restart() {
  started = std::chrono::steady_clock::now();
  seconds_before = 0;
  evaluations = 0;
}

void RunProgress::resume(const GenerationSnapshot& snapshot) {
  seed = snapshot.seed;
  evaluations = snapshot.evaluations;
  seconds_before = snapshot.seconds;
  started = std::chrono::steady_clock::now();
  locked_genes = lockedGeneMap(snapshot.locked_genes);
}

double RunProgress::elapsedSeconds() const {
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;
  return seconds_before + elapsed.count();
}

void RunProgress::lockGene(std::size_t index, double value) { locked_genes[index] = clampedGene(value); }

GenerationStats generationStats(const Population& population, double best, std::uint64_t evaluations) {
  GenerationStats stats;
  stats.generation = population.generation;
  stats.best = best;
  stats.mean = meanFitness(population);
  stats.worst = population.individuals.back().result.fitness;
  stats.diversity = diversity(population);
  stats.evaluations = evaluations;
  return stats;
}

Diagnostics checkInjectedGenome(std::span<const double> genome, std::size_t dimension, const Population& population) {
  Diagnostics diagnostics;
  if (genome.size() != dimension)
    diagnostics.error(
        {}, "an injected genome needs " + std::to_string(dimension) + " genes, got " + std::to_string(genome.size()));
  else if (population.empty()) diagnostics.error({}, "there is no population to inject a genome into yet");
  return diagnostics;
}

double clampedGene(double gene) { return std::isnan(gene) ? 0.0 : std::clamp(gene, 0.0, 1.0); }

}  // namespace gac::ga
