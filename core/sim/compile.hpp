#pragma once
// Project -> Model: validation of everything the simulation relies on, then precomputation.

#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::sim {

/// Validates `project` and builds its Model; on failure returns every problem found, each
/// at its element's SourceRef (or at the element's model path when it has none).
Result<Model> compile(const Project& project);

}  // namespace gac::sim
