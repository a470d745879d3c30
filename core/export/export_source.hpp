#pragma once
// What `gac export` (and the editor's export) animates: a project and one genome, from a
// run directory (its project.gac.json and best.genome.json) or from a project with a
// genome file or the animation kept in the document (evolution.animation_genome).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fitness/animation_problem.hpp"
#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

struct ExportSource {
  Project project;                                          // as loaded (environment file made absolute)
  std::shared_ptr<const fitness::AnimationProblem> problem;  // compiled, with the start state
  std::vector<double> genome;                               // problem->dimension() genes in [0,1]
  std::string genome_origin;                                // where the genome came from, for messages
  std::optional<std::filesystem::path> run_directory;       // set when SOURCE was a run directory
};

/// True when `path` is a folder holding a run's project.gac.json and best.genome.json.
bool isRunDirectory(const std::filesystem::path& path);

/// Loads SOURCE: a run directory, a project folder, a `.gac.json` or a thesis folder. The
/// genome is `genome_file` when given, else the run's best genome, else the project's kept
/// animation; a project with neither is an error that says what to pass.
Result<ExportSource> loadExportSource(const std::filesystem::path& source,
                                      const std::optional<std::filesystem::path>& genome_file = std::nullopt);

/// An ExportSource for a project already in memory (the editor's document) and a genome.
Result<ExportSource> makeExportSource(Project project, std::vector<double> genome, std::string genome_origin);

}  // namespace gac::exports
