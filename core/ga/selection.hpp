#pragma once
// Choosing parents (thesis 3.3.1) from a population sorted best first.

#include <cstddef>
#include <vector>

#include "core/ga/population.hpp"
#include "core/util/random.hpp"

namespace gac::ga {

/// The two parents of a child, as indices into the sorted population. Parent 1 is the one
/// whose gene a mutation starts from.
struct ParentPair {
  std::size_t first = 0;
  std::size_t second = 0;
};

/// Roulette wheel for minimisation by linear ranking: the individual of rank i (0 = best)
/// among M has weight M - i, so probability 2 (M - i) / (M (M + 1)). Ranking (instead of
/// fitness-proportional weights) works for any sign and scale of fitness: a huge penalty
/// of one individual does not flatten everybody else's chances.
double rouletteProbability(std::size_t rank, std::size_t population_size);

/// One roulette spin: an index drawn with rouletteProbability (population_size > 0).
std::size_t spinRoulette(std::size_t population_size, RandomStream& random);

/// Both parents by two independent roulette spins.
ParentPair selectByRoulette(std::size_t population_size, RandomStream& random);

/// The elite of category selection: walking the population best first, an individual
/// joins unless its genomeDistance to a better elite member is below similarity_threshold;
/// stops at elite_size members (fewer if the population runs out). Indices, best first.
std::vector<std::size_t> selectDiverseElite(const Population& population, std::size_t elite_size,
                                            double similarity_threshold);

/// Category selection: parent 1 uniformly from the elite, parent 2 uniformly from everybody.
ParentPair selectByCategory(const std::vector<std::size_t>& elite, std::size_t population_size,
                            RandomStream& random);

}  // namespace gac::ga
