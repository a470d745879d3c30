#pragma once
// Stable 64-bit hashes (FNV-1a over a fixed little-endian encoding) for checking that two
// runs, two states or two settings are bit-identical; their 16-digit hex text.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace gac {

/// FNV-1a 64: feed values in order, read value().
class Fnv1a64 {
 public:
  /// Adds `size` raw bytes in memory order (the exact bits of in-memory values).
  void addBytes(const void* data, std::size_t size);
  /// Adds the eight bytes of value, least significant first.
  void add(std::uint64_t value);
  /// Adds the exact bits of value.
  void add(double value);
  /// Adds the length and the bytes of text.
  void add(std::string_view text);
  std::uint64_t value() const { return state_; }

 private:
  void addByte(unsigned char byte) {
    state_ ^= byte;
    state_ *= 0x100000001b3ULL;
  }
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

/// value as 16 lower-case hex digits.
std::string toHex(std::uint64_t value);

}  // namespace gac
