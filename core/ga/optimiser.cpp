#include "core/ga/optimiser.hpp"

#include "core/ga/cmaes_optimiser.hpp"
#include "core/ga/genetic_algorithm.hpp"

namespace gac::ga {

std::unique_ptr<Optimiser> makeOptimiser(const Problem& problem, const GaSettings& settings, int thread_count) {
  if (settings.optimiser == OptimiserKind::Cmaes)
    return std::make_unique<CmaesOptimiser>(problem, settings, thread_count);
  return std::make_unique<GeneticAlgorithm>(problem, settings, thread_count);
}

}  // namespace gac::ga
