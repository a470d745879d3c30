#pragma once
// Loading and saving projects: the native JSON file (`NAME.gac.json`) and the thesis'
// folder of Structure.xml, Phenotype.xml and Application_inputs.xml (appendix A).
// See docs/file-formats.md for both formats.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// The only JSON project format version this build reads and writes.
inline constexpr int kProjectFormatVersion = 1;
/// File name suffix of native project files.
inline constexpr std::string_view kProjectFileSuffix = ".gac.json";

/// Loads a `.gac.json` file, a folder holding exactly one `.gac.json`, or a thesis folder
/// (Structure.xml required). Fails on any format or validation error; warnings come along.
Result<Project> loadProject(const std::filesystem::path& path);

/// Parses and validates a native JSON project; `file_name` is used in messages only.
Result<Project> parseProjectJson(std::string_view text, const std::string& file_name);

/// The native JSON text of `project` (format_version 1, two-space indent, final newline).
std::string projectToJson(const Project& project);

/// Writes `project` as JSON to `path` atomically (temp file + rename).
Diagnostics saveProjectJson(const Project& project, const std::filesystem::path& path);

/// Loads and validates a thesis folder; Phenotype.xml and Application_inputs.xml are optional.
Result<Project> loadThesisFolder(const std::filesystem::path& folder);

/// Writes Structure.xml, Phenotype.xml and Application_inputs.xml into `folder` (created
/// if missing), each atomically.
Diagnostics saveThesisFolder(const Project& project, const std::filesystem::path& folder);

/// The thesis files of `project` as (file name, XML text): Structure.xml, Phenotype.xml,
/// Application_inputs.xml, in that order.
std::vector<std::pair<std::string, std::string>> thesisXmlFiles(const Project& project);

/// The folder the project at `path` lives in (`path` itself when it is a folder): what
/// the project's relative file names (its environment state file) are relative to.
std::filesystem::path projectFolder(const std::filesystem::path& path);

/// True when `path` names a native project file (ends in `.gac.json`).
bool isProjectJsonPath(const std::filesystem::path& path);

}  // namespace gac::io
