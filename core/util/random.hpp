#pragma once
// Reproducible randomness (the optimisers, random genomes). Every draw comes from an engine
// seeded by mixing (master seed, generation, individual, purpose), so a run is the same
// on any thread count and in any evaluation order, and a resumed run needs no engine state.
// Doubles are made from raw engine bits by us (not std::uniform_real_distribution,
// whose output differs between standard libraries), so files are portable.

#include <cstdint>
#include <span>

namespace gac {

/// What a stream of random numbers is used for; part of the seed derivation so that
/// different uses never share a stream.
enum class RandomPurpose : std::uint64_t {
  RandomGenome = 1,  // a fresh random individual (first generation, discarded ones)
  Selection = 2,     // choosing the parents of one child
  Breeding = 3,      // mutation-or-crossover draws for the genes of one child
  CmaesSample = 4,   // CMA-ES: the standard normal vector of one sample (individual = its index)
  CmaesStart = 5,    // CMA-ES: the start mean of one restart (generation = the restart number)
};

/// A bijective 64-bit mixing function with good avalanche: SplitMix64's first output from
/// state `value`.
std::uint64_t mix64(std::uint64_t value);

/// The seed of the stream for (seed, generation, individual, purpose).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t generation, std::uint64_t individual,
                         RandomPurpose purpose);

/// SplitMix64 (Steele, Lea & Flood 2014) as a stream: state advances by a fixed odd
/// constant and each output is mix64(state). A fixed, portable algorithm that passes
/// BigCrush and, unlike std::mt19937_64 (2.5 KB of state, ~1.5 us to seed), costs nothing to
/// seed, which matters because every child of every generation seeds fresh streams.
class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  /// The next 64 random bits.
  result_type operator()();

 private:
  std::uint64_t state_;
};

/// Uniform in [0, 1) from 64 random bits: their top 53 times 2^-53.
double unitInterval(std::uint64_t bits);

/// A stream of random numbers: SplitMix64 plus portable conversions to doubles and indices.
class RandomStream {
 public:
  /// The stream for (seed, generation, individual, purpose).
  RandomStream(std::uint64_t seed, std::uint64_t generation, std::uint64_t individual,
               RandomPurpose purpose);

  /// Uniform in [0, 1): unitInterval of one engine output.
  double uniform01();
  /// Uniform in [low, high) (for low < high).
  double uniform(double low, double high);
  /// Uniform integer in [0, count) without modulo bias (count > 0).
  std::uint64_t uniformIndex(std::uint64_t count);

 private:
  SplitMix64 engine_;
};

/// Fills `out` with independent standard normal numbers from `random` (Marsaglia's polar
/// method, two per accepted pair; only +, *, log and sqrt, so portable bit for bit wherever
/// std::log and std::sqrt are correctly rounded the same way).
void fillStandardNormal(RandomStream& random, std::span<double> out);

}  // namespace gac
