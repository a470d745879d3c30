#pragma once
// Project -> Model: names resolved to indices, units converted, the multibody trees laid out.

#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::sim {

/// Builds `project`'s Model. It runs validateProject first (core/model/validation holds every
/// rule) and fails with its problems, each at the element's SourceRef or model path, if it
/// finds an error; a compiled Model carries no diagnostics (the loader reported the warnings).
Result<Model> compile(const Project& project);

}  // namespace gac::sim
