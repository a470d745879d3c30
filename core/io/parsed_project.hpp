#pragma once
// What a reader hands to the loader: the project, where each of its parts came from (so
// validation can report real lines) and the problems found while reading.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/model/project.hpp"
#include "core/model/validation.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

struct ParsedProject {
  Project project;
  SourceIndex sources;
  Diagnostics diagnostics;  // format problems only; validation runs afterwards
};

/// Reads a native JSON project without semantic validation.
ParsedProject readProjectJson(std::string_view text, const std::string& file_name);

/// Reads a thesis folder (Structure.xml, optional Phenotype.xml and Application_inputs.xml)
/// without semantic validation.
ParsedProject readThesisFolder(const std::filesystem::path& folder);

/// The same diagnostics ordered by line (stable), so they read in file order.
Diagnostics sortedByLine(const Diagnostics& diagnostics);

/// Runs validateProject with the reader's sources and turns the whole into a Result.
Result<Project> finishLoading(ParsedProject parsed);

}  // namespace gac::io
