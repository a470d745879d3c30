#pragma once
// Reproducible random genomes for `gac simulate --random-genome`, benchmarks and tests.

#include <cstdint>
#include <vector>

namespace gac::sim {

/// `length` genes uniform in [0,1), the same for the same seed on every platform (splitmix64).
std::vector<double> randomGenome(std::size_t length, std::uint64_t seed);

}  // namespace gac::sim
