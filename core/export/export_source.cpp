#include "core/export/export_source.hpp"

#include <system_error>

#include "core/evolution/run_directory.hpp"
#include "core/evolution/run_session.hpp"
#include "core/io/project_files.hpp"
#include "core/io/simulation_report.hpp"
#include "core/model/genome_layout.hpp"

namespace gac::exports {

namespace fs = std::filesystem;

namespace {

using SourceResult = Result<ExportSource>;

SourceResult failure(const fs::path& where, const std::string& message) {
  Diagnostics diagnostics;
  diagnostics.error({where.string(), 0, ""}, message);
  return SourceResult::failure(diagnostics);
}

}  // namespace

bool isRunDirectory(const fs::path& path) {
  std::error_code error;
  const evolution::RunDirectory run{path};
  return fs::is_directory(path, error) && fs::is_regular_file(run.project(), error) &&
         fs::is_regular_file(run.bestGenome(), error);
}

Result<ExportSource> makeExportSource(Project project, std::vector<double> genome, std::string genome_origin) {
  Diagnostics diagnostics;
  auto problem = evolution::createRunProblem(project);
  diagnostics.append(problem.diagnostics());
  if (!problem) return SourceResult::failure(diagnostics);
  if (genome.size() != problem.value()->dimension()) {
    diagnostics.error({genome_origin, 0, "/genome"}, "has " + std::to_string(genome.size()) +
                                                         " genes; the project needs " +
                                                         std::to_string(problem.value()->dimension()) + " (" +
                                                         describeGenomeLength(project.task) + ")");
    return SourceResult::failure(diagnostics);
  }
  ExportSource source;
  source.project = std::move(project);
  source.problem = std::move(problem).value();
  source.genome = std::move(genome);
  source.genome_origin = std::move(genome_origin);
  return SourceResult(std::move(source), diagnostics);
}

Result<ExportSource> loadExportSource(const fs::path& source, const std::optional<fs::path>& genome_file) {
  std::error_code error;
  if (!fs::exists(source, error)) return failure(source, "no such run directory or project");
  const bool run = isRunDirectory(source);
  const evolution::RunDirectory directory{source};
  auto project = io::loadProject(run ? directory.project() : source);
  if (!project) return SourceResult::failure(project.diagnostics());
  Diagnostics diagnostics = project.diagnostics();
  Project loaded = std::move(project).value();
  // A run's project already names its environment file absolutely; a project's is relative
  // to its own folder.
  if (!run) evolution::makeEnvironmentFileAbsolute(loaded, io::projectFolder(source));

  std::vector<double> genome;
  std::string origin;
  if (genome_file) {
    auto read = io::readGenomeInput(*genome_file);
    diagnostics.append(read.diagnostics());
    if (!read) return SourceResult::failure(diagnostics);
    genome = std::move(read).value();
    origin = genome_file->string();
  } else if (run) {
    auto read = io::readGenomeInput(directory.bestGenome());
    diagnostics.append(read.diagnostics());
    if (!read) return SourceResult::failure(diagnostics);
    genome = std::move(read).value();
    origin = directory.bestGenome().string();
  } else if (!loaded.evolution.animation_genome.empty()) {
    genome = loaded.evolution.animation_genome;
    origin = source.string() + ": evolution.animation_genome";
  } else {
    diagnostics.error({source.string(), 0, ""},
                      "the project keeps no animation (evolution.animation_genome); pass --genome FILE or a run "
                      "directory");
    return SourceResult::failure(diagnostics);
  }
  auto made = makeExportSource(std::move(loaded), std::move(genome), origin);
  diagnostics.append(made.diagnostics());
  if (!made) return SourceResult::failure(diagnostics);
  ExportSource result = std::move(made).value();
  if (run) result.run_directory = source;
  return SourceResult(std::move(result), diagnostics);
}

}  // namespace gac::exports
