#include "core/sim/random_genome.hpp"

#include "core/util/random.hpp"

namespace gac::sim {

std::vector<double> randomGenome(std::size_t length, std::uint64_t seed) {
  std::vector<double> genome(length);
  SplitMix64 engine(seed);
  for (double& gene : genome) gene = unitInterval(engine());
  return genome;
}

}  // namespace gac::sim
