#include "core/ga/breeding.hpp"

#include "core/ga/crossover.hpp"

namespace gac::ga {

std::vector<double> breedGenome(const Individual& parent1, const Individual& parent2,
                                CrossoverMethod crossover, double mutation_probability,
                                double mutation_range, RandomStream& random) {
  const double blend_weight = random.uniform01();  // eq. 3.5: one r for the whole child
  const double fitness_weight =
      fitnessProportionedWeight(parent1.result.fitness, parent2.result.fitness);
  std::vector<double> genome(parent1.genome.size());
  for (std::size_t i = 0; i < genome.size(); ++i) {
    if (random.uniform01() < mutation_probability) {
      genome[i] = mutateGene(parent1.genome[i], random.uniform(-mutation_range, mutation_range));
      continue;
    }
    double weight = 0.5;
    switch (crossover) {
      case CrossoverMethod::Linear: weight = random.uniform01(); break;  // eq. 3.4: r per gene
      case CrossoverMethod::Blend: weight = blend_weight; break;
      case CrossoverMethod::FitnessProportioned: weight = fitness_weight; break;
    }
    genome[i] = crossGene(parent1.genome[i], parent2.genome[i], weight);
  }
  return genome;
}

}  // namespace gac::ga
