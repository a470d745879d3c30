#pragma once
// Bit-for-bit equality of doubles, how determinism checks compare results: `==` would call
// -0.0 and 0.0 the same and a NaN different from itself, and memcmp on a double compares an
// object representation the language does not promise to be unique.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>

namespace gac {

inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline bool sameBits(std::span<const double> a, std::span<const double> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](double x, double y) { return sameBits(x, y); });
}

}  // namespace gac
