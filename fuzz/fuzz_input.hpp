#pragma once
// The bytes libFuzzer hands a target, as the text a reader parses.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gac::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace gac::fuzz
