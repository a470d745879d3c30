#include "core/util/random.hpp"

#include <cmath>

namespace gac {

namespace {

constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio, odd

/// SplitMix64's output function (its state increment is done by the caller).
std::uint64_t mixBits(std::uint64_t value) {
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

}  // namespace

SplitMix64::result_type SplitMix64::operator()() {
  state_ += kGoldenGamma;
  return mixBits(state_);
}

std::uint64_t mix64(std::uint64_t value) { return mixBits(value + kGoldenGamma); }

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t generation, std::uint64_t individual,
                         RandomPurpose purpose) {
  // Chain the mixer so that every component changes every bit of the result.
  std::uint64_t state = mix64(seed);
  state = mix64(state ^ generation);
  state = mix64(state ^ individual);
  return mix64(state ^ static_cast<std::uint64_t>(purpose));
}

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t generation, std::uint64_t individual,
                           RandomPurpose purpose)
    : engine_(deriveSeed(seed, generation, individual, purpose)) {}

double unitInterval(std::uint64_t bits) {
  constexpr double two_to_minus_53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(bits >> 11) * two_to_minus_53;
}

double RandomStream::uniform01() { return unitInterval(engine_()); }

double RandomStream::uniform(double low, double high) { return low + (high - low) * uniform01(); }

std::uint64_t RandomStream::uniformIndex(std::uint64_t count) {
  // Reject the top partial block of 2^64 so every index is equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % count);
  std::uint64_t bits = engine_();
  while (bits >= limit) bits = engine_();
  return bits % count;
}

void fillStandardNormal(RandomStream& random, std::span<double> out) {
  for (std::size_t i = 0; i < out.size(); i += 2) {
    double u = 0, v = 0, s = 0;
    do {
      u = 2.0 * random.uniform01() - 1.0;
      v = 2.0 * random.uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    out[i] = u * factor;
    if (i + 1 < out.size()) out[i + 1] = v * factor;
  }
}

}  // namespace gac
