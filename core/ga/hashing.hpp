#pragma once
// Stable 64-bit hashes (FNV-1a over a fixed little-endian encoding) for checking that two
// runs or two settings are bit-identical.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/model/evolution_settings.hpp"

namespace gac::ga {

/// FNV-1a 64: feed values in order, read value().
class Fnv1a64 {
 public:
  /// Adds the eight bytes of value, least significant first.
  void add(std::uint64_t value);
  /// Adds the exact bits of value.
  void add(double value);
  /// Adds the length and the bytes of text.
  void add(std::string_view text);
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

/// Hash of every setting that shapes the search: all of GaSettings except `threads`
/// (results never depend on it), `load_generation` and `generation_file`; `optimiser` and
/// `cmaes` only for a CMA-ES run (a GA run's hash is unchanged by them).
std::uint64_t settingsHash(const GaSettings& settings);

/// value as 16 lower-case hex digits.
std::string toHex(std::uint64_t value);

}  // namespace gac::ga
