#include "core/util/hashing.hpp"

#include <bit>
#include <string>

namespace gac {

void Fnv1a64::addBytes(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) addByte(bytes[i]);
}

void Fnv1a64::add(std::uint64_t value) {
  for (int byte = 0; byte < 8; ++byte) addByte(static_cast<unsigned char>((value >> (8 * byte)) & 0xffU));
}

void Fnv1a64::add(double value) { add(std::bit_cast<std::uint64_t>(value)); }

void Fnv1a64::add(std::string_view text) {
  add(static_cast<std::uint64_t>(text.size()));
  for (char c : text) addByte(static_cast<unsigned char>(c));
}

std::string toHex(std::uint64_t value) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = digits[value & 0xfU];
    value >>= 4;
  }
  return text;
}

}  // namespace gac
