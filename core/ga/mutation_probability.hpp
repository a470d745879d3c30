#pragma once
// The probability that a gene is mutated instead of crossed (thesis 3.3.3).

#include "core/model/evolution_settings.hpp"

namespace gac::ga {

/// Dynamic mutation probability, thesis eq. 3.7:
///   p = (Mp - mp) (1 - exp(-phi / (RF * Gi / GT))) + mp
/// Mp, mp = max/min probability, phi = current best fitness, RF = normaliser, Gi / GT =
/// generation fraction. Gi <= 0 gives Mp (the limit); the result is kept in [mp, Mp]
/// (phi is assumed non-negative, as in the thesis).
double dynamicMutationProbability(double max_probability, double min_probability,
                                  double best_fitness, double normalizer, int generation,
                                  int total_generations);

/// The probability in effect when breeding from a population of `generation` whose best
/// fitness is best_fitness: the static value, or eq. 3.7.
double mutationProbability(const GaSettings& settings, double best_fitness, int generation);

}  // namespace gac::ga
