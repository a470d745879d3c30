#include "core/sim/random_genome.hpp"

namespace gac::sim {

std::vector<double> randomGenome(std::size_t length, std::uint64_t seed) {
  std::vector<double> genome(length);
  std::uint64_t state = seed;
  for (double& gene : genome) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    gene = static_cast<double>(z >> 11) * 0x1.0p-53;  // 53 random bits
  }
  return genome;
}

}  // namespace gac::sim
