#pragma once
// Semantic checks of a Project that do not depend on any file format: names, references,
// joint graph, positive sizes, finite numbers, probabilities, GA sizes, key-pose times.

#include <map>
#include <string>

#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac {

/// Where each part of a project was read from, keyed by its model path (the JSON pointer
/// of the native format, e.g. "/structure/bodies/2/mass"). Loaders fill it so that
/// validation messages carry the real file and line of the offending value.
using SourceIndex = std::map<std::string, SourceRef>;

/// Every semantic problem of `project`; places come from each element's `source`.
Diagnostics validateProject(const Project& project);

/// Same checks; a problem at model path P is reported at `sources[P]`, else at the closest
/// ancestor path found there, else at the element's `source`, else at P itself.
Diagnostics validateProject(const Project& project, const SourceIndex& sources);

}  // namespace gac
