#include "core/ga/mutation_probability.hpp"

#include <algorithm>
#include <cmath>

namespace gac::ga {

double dynamicMutationProbability(double max_probability, double min_probability,
                                  double best_fitness, double normalizer, int generation,
                                  int total_generations) {
  if (generation <= 0 || total_generations <= 0) return max_probability;
  const double generation_fraction =
      static_cast<double>(generation) / static_cast<double>(total_generations);
  const double exponent = best_fitness / (normalizer * generation_fraction);
  const double probability =
      (max_probability - min_probability) * (1.0 - std::exp(-exponent)) + min_probability;
  const double low = std::min(min_probability, max_probability);
  const double high = std::max(min_probability, max_probability);
  return std::isnan(probability) ? high : std::clamp(probability, low, high);
}

double mutationProbability(const GaSettings& settings, double best_fitness, int generation) {
  if (settings.mutation_mode == MutationMode::Static) return settings.mutation_probability;
  return dynamicMutationProbability(settings.max_mutation_probability,
                                    settings.min_mutation_probability, best_fitness,
                                    settings.mutation_probability_normalizer, generation,
                                    settings.number_of_generations);
}

}  // namespace gac::ga
