#pragma once
// Making one child from two parents gene by gene (thesis 3.3, figure 2.10 D-I): for each
// gene draw r; if r < mutation probability the gene is parent 1's plus U[-range, range]
// (kept in [0,1]), otherwise the selected crossover mixes the parents' genes.

#include <vector>

#include "core/ga/population.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/random.hpp"

namespace gac::ga {

/// The child genome of parent1 and parent2 (genomes of equal length). Draws, in order: the
/// blend weight (always, used by blend crossover), then per gene r and either the mutation
/// offset or (linear crossover) the gene's weight.
std::vector<double> breedGenome(const Individual& parent1, const Individual& parent2,
                                CrossoverMethod crossover, double mutation_probability,
                                double mutation_range, RandomStream& random);

}  // namespace gac::ga
