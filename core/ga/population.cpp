#include "core/ga/population.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/hashing.hpp"

namespace gac::ga {

void sortBestFirst(Population& population) {
  std::stable_sort(population.individuals.begin(), population.individuals.end(),
                   [](const Individual& a, const Individual& b) {
                     const double fa = a.result.fitness;
                     const double fb = b.result.fitness;
                     if (std::isnan(fa)) return false;
                     if (std::isnan(fb)) return true;
                     return fa < fb;
                   });
}

double meanFitness(const Population& population) {
  if (population.individuals.empty()) return 0.0;
  double sum = 0.0;
  for (const Individual& individual : population.individuals) sum += individual.result.fitness;
  return sum / static_cast<double>(population.individuals.size());
}

double diversity(const Population& population) {
  const auto& individuals = population.individuals;
  if (individuals.size() < 2 || individuals.front().genome.empty()) return 0.0;
  const std::size_t genes = individuals.front().genome.size();
  const double count = static_cast<double>(individuals.size());
  double sum_of_deviations = 0.0;
  for (std::size_t gene = 0; gene < genes; ++gene) {
    double mean = 0.0;
    for (const Individual& individual : individuals) mean += individual.genome[gene];
    mean /= count;
    double variance = 0.0;
    for (const Individual& individual : individuals) {
      const double offset = individual.genome[gene] - mean;
      variance += offset * offset;
    }
    sum_of_deviations += std::sqrt(variance / count);
  }
  return sum_of_deviations / static_cast<double>(genes);
}

double genomeDistance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

std::uint64_t populationHash(const Population& population) {
  Fnv1a64 hash;
  hash.add(static_cast<std::uint64_t>(population.individuals.size()));
  for (const Individual& individual : population.individuals) {
    for (double gene : individual.genome) hash.add(gene);
    hash.add(individual.result.fitness);
  }
  return hash.value();
}

}  // namespace gac::ga
