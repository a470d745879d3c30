#pragma once
// Mixing two parents' genes (thesis 3.3.2, eqs. 3.4-3.6) and mutating one (3.3.3).

namespace gac::ga {

/// Linear and blend crossover (eqs. 3.4, 3.5): g1 r + g2 (1 - r). Linear draws a fresh r
/// per gene, blend one r per child; the formula is the same.
double crossGene(double parent1_gene, double parent2_gene, double weight);

/// The weight of parent 1 in fitness-proportioned crossover (eq. 3.6) for MINIMISATION:
/// w1 = phi2 / (phi1 + phi2), so the better (lower) parent contributes more. (The thesis
/// writes f = phi1 / (phi1 + phi2), which would favour the worse parent of a minimisation
/// problem.) Fitness is assumed non-negative, as in the thesis; if the sum is not a
/// positive finite number the better parent gets weight 1 (0.5 on a tie), and the result
/// is kept in [0,1].
double fitnessProportionedWeight(double parent1_fitness, double parent2_fitness);

/// A mutated gene: parent 1's gene plus offset (drawn from U[-range, range]), kept in [0,1].
double mutateGene(double parent1_gene, double offset);

}  // namespace gac::ga
