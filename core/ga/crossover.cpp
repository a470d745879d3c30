#include "core/ga/crossover.hpp"

#include <algorithm>
#include <cmath>

namespace gac::ga {

double crossGene(double parent1_gene, double parent2_gene, double weight) {
  return parent1_gene * weight + parent2_gene * (1.0 - weight);
}

double fitnessProportionedWeight(double parent1_fitness, double parent2_fitness) {
  const double sum = parent1_fitness + parent2_fitness;
  if (!(std::isfinite(sum) && sum > 0.0)) {
    if (parent1_fitness < parent2_fitness) return 1.0;
    if (parent2_fitness < parent1_fitness) return 0.0;
    return 0.5;
  }
  return std::clamp(parent2_fitness / sum, 0.0, 1.0);
}

double mutateGene(double parent1_gene, double offset) {
  return std::clamp(parent1_gene + offset, 0.0, 1.0);
}

}  // namespace gac::ga
