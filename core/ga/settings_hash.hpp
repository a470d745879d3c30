#pragma once
// The hash that tells whether two runs searched with the same settings.

#include <cstdint>

#include "core/model/evolution_settings.hpp"

namespace gac::ga {

/// Hash of every setting that shapes the search: all of GaSettings except `threads`
/// (results never depend on it), `load_generation` and `generation_file`; `optimiser` and
/// `cmaes` only for a CMA-ES run (a GA run's hash is unchanged by them).
std::uint64_t settingsHash(const GaSettings& settings);

}  // namespace gac::ga
