#pragma once
// `gac info --json`: a project summary as a JSON object with snake_case keys.

#include <string>

#include "core/model/project_summary.hpp"

namespace gac::io {

/// The summary as one JSON object (two-space indent, final newline); `path` is where the
/// project was loaded from.
std::string summaryToJson(const ProjectSummary& summary, const std::string& path);

}  // namespace gac::io
