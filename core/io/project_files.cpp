// Finding and loading a project from whatever path the user gave.

#include "core/io/project_files.hpp"

#include <algorithm>
#include <vector>

#include "core/io/atomic_write.hpp"
#include "core/io/parsed_project.hpp"
#include "core/model/validation.hpp"

namespace gac::io {

namespace {

namespace fs = std::filesystem;

Result<Project> failure(const fs::path& path, const std::string& message) {
  Diagnostics diagnostics;
  diagnostics.error({path.string(), 0, ""}, message);
  return Result<Project>::failure(diagnostics);
}

Result<Project> loadProjectJsonFile(const fs::path& path) { return readParsedFile(path, parseProjectJson); }

/// The `.gac.json` files directly inside `folder`, sorted by name.
std::vector<fs::path> projectFilesIn(const fs::path& folder) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (isProjectJsonPath(entry.path()) && entry.is_regular_file(ec)) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

fs::path projectFolder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) ? path : path.parent_path();
}

bool isProjectJsonPath(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.size() > kProjectFileSuffix.size() && name.ends_with(kProjectFileSuffix);
}

Diagnostics sortedByLine(const Diagnostics& diagnostics) {
  std::vector<Diagnostic> items = diagnostics.items();
  std::stable_sort(items.begin(), items.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.where.line < b.where.line; });
  Diagnostics sorted;
  for (auto& item : items) sorted.add(std::move(item));
  return sorted;
}

Result<Project> finishLoading(ParsedProject parsed) {
  if (parsed.diagnostics.hasErrors()) return Result<Project>::failure(std::move(parsed.diagnostics));
  parsed.diagnostics.append(validateProject(parsed.project, parsed.sources));
  if (parsed.diagnostics.hasErrors()) return Result<Project>::failure(std::move(parsed.diagnostics));
  return Result<Project>(std::move(parsed.project), std::move(parsed.diagnostics));
}

Result<Project> loadProject(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return failure(path, "no such file or folder");
  if (!fs::is_directory(path, ec)) {
    if (isProjectJsonPath(path)) return loadProjectJsonFile(path);
    if (path.filename() == "Structure.xml") return finishLoading(readThesisFolder(path.parent_path()));
    return failure(path, "not a project: expected a .gac.json file, a folder holding one, or a thesis folder");
  }
  const std::vector<fs::path> project_files = projectFilesIn(path);
  if (project_files.size() == 1) return loadProjectJsonFile(project_files.front());
  if (project_files.size() > 1) {
    std::string names;
    for (const auto& file : project_files) names += (names.empty() ? "" : ", ") + file.filename().string();
    return failure(path, "the folder holds " + std::to_string(project_files.size()) +
                             " .gac.json files (" + names + "); name the one to use");
  }
  std::error_code structure_ec;
  if (fs::exists(path / "Structure.xml", structure_ec)) return finishLoading(readThesisFolder(path));
  return failure(path, "the folder holds neither a .gac.json file nor a thesis Structure.xml");
}

}  // namespace gac::io
