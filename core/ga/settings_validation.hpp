#pragma once
// Checks that GA settings make sense before a run starts.

#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

/// Every problem with settings (each names its GA_settings or Optimiser attribute); `where` gives the
/// file and line the settings came from (may be empty).
Diagnostics validateGaSettings(const GaSettings& settings, const SourceRef& where = {});

}  // namespace gac::ga
