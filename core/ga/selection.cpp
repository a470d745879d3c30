#include "core/ga/selection.hpp"

namespace gac::ga {

double rouletteProbability(std::size_t rank, std::size_t population_size) {
  const double m = static_cast<double>(population_size);
  return 2.0 * (m - static_cast<double>(rank)) / (m * (m + 1.0));
}

std::size_t spinRoulette(std::size_t population_size, RandomStream& random) {
  // Integer weights M, M-1, ..., 1 total M(M+1)/2: draw a ticket, find whose it is.
  const std::uint64_t m = population_size;
  std::uint64_t ticket = random.uniformIndex(m * (m + 1) / 2);
  for (std::size_t rank = 0; rank < population_size; ++rank) {
    const std::uint64_t weight = m - rank;
    if (ticket < weight) return rank;
    ticket -= weight;
  }
  return population_size - 1;  // unreachable: the tickets sum to the total
}

ParentPair selectByRoulette(std::size_t population_size, RandomStream& random) {
  ParentPair parents;
  parents.first = spinRoulette(population_size, random);
  parents.second = spinRoulette(population_size, random);
  return parents;
}

std::vector<std::size_t> selectDiverseElite(const Population& population, std::size_t elite_size,
                                            double similarity_threshold) {
  std::vector<std::size_t> elite;
  const auto& individuals = population.individuals;
  for (std::size_t candidate = 0; candidate < individuals.size() && elite.size() < elite_size;
       ++candidate) {
    bool too_similar = false;
    for (std::size_t member : elite) {
      if (genomeDistance(individuals[candidate].genome, individuals[member].genome) <
          similarity_threshold) {
        too_similar = true;
        break;
      }
    }
    if (!too_similar) elite.push_back(candidate);
  }
  return elite;
}

ParentPair selectByCategory(const std::vector<std::size_t>& elite, std::size_t population_size,
                            RandomStream& random) {
  ParentPair parents;
  parents.first = elite[random.uniformIndex(elite.size())];
  parents.second = random.uniformIndex(population_size);
  return parents;
}

}  // namespace gac::ga
