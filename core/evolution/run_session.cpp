#include "core/evolution/run_session.hpp"

#include <algorithm>
#include <thread>
#include <utility>

#include "core/evolution/run_results.hpp"
#include "core/io/environment_state_file.hpp"
#include "core/io/generation_file.hpp"
#include "core/io/project_files.hpp"

namespace gac::evolution {

namespace fs = std::filesystem;

void makeEnvironmentFileAbsolute(Project& project, const fs::path& base) {
  if (!project.evolution.load_environment) return;
  fs::path file = project.evolution.load_environment_file;
  if (file.is_relative()) file = base / file;
  project.evolution.load_environment_file = fs::absolute(file).lexically_normal().string();
}

Result<std::shared_ptr<const fitness::AnimationProblem>> createRunProblem(const Project& project) {
  using ProblemResult = Result<std::shared_ptr<const fitness::AnimationProblem>>;
  std::optional<fitness::StartState> start;
  if (project.evolution.load_environment) {
    auto state = io::loadEnvironmentState(project.evolution.load_environment_file);
    if (!state) return ProblemResult::failure(state.diagnostics());
    start = fitness::StartState{std::move(state).value(), project.evolution.load_environment_file};
  }
  return fitness::AnimationProblem::create(project, std::move(start));
}

namespace {

// Compiles the run's project and saves it as run: the last steps of a new and a resumed run.
Result<PreparedRun> compileAndSave(PreparedRun run, Diagnostics diagnostics) {
  auto problem = createRunProblem(run.project);
  diagnostics.append(problem.diagnostics());
  if (!problem) return Result<PreparedRun>::failure(diagnostics);
  run.problem = std::move(problem).value();
  fitness::EvaluationRequest kept;
  kept.capture_final_state = run.project.evolution.save_environment_at_last_frame;
  run.best = std::make_shared<BestEvaluation>(run.problem, kept);
  std::error_code error;
  fs::create_directories(run.directory.root, error);
  if (error) {
    diagnostics.error({run.directory.root.string(), 0, ""}, "cannot create the run directory: " + error.message());
    return Result<PreparedRun>::failure(diagnostics);
  }
  diagnostics.append(io::saveProjectJson(run.project, run.directory.project()));
  if (diagnostics.hasErrors()) return Result<PreparedRun>::failure(diagnostics);
  return Result<PreparedRun>(std::move(run), diagnostics);
}

}  // namespace

Result<PreparedRun> prepareNewRun(Project project, const RunDirectory& directory) {
  Diagnostics diagnostics;
  if (fs::exists(directory.generationFile()) || fs::exists(directory.summary())) {
    diagnostics.error({directory.root.string(), 0, ""},
                      "already holds a run; use --resume to continue it, or another --out");
    return Result<PreparedRun>::failure(diagnostics);
  }
  return compileAndSave(PreparedRun{directory, std::move(project), nullptr, std::nullopt, nullptr}, diagnostics);
}

Result<PreparedRun> prepareResumedRun(const RunDirectory& directory, const std::function<void(Project&)>& adjust) {
  Diagnostics diagnostics;
  auto loaded = io::loadProject(directory.project());
  diagnostics.append(loaded.diagnostics());
  if (!loaded) {
    diagnostics.error({directory.project().string(), 0, ""}, "cannot resume: no project of a run here");
    return Result<PreparedRun>::failure(diagnostics);
  }
  PreparedRun run{directory, std::move(loaded).value(), nullptr, std::nullopt, nullptr};
  if (adjust) adjust(run.project);
  if (fs::exists(directory.generationFile())) {
    auto snapshot = io::readGenerationFile(directory.generationFile());
    diagnostics.append(snapshot.diagnostics());
    if (!snapshot) return Result<PreparedRun>::failure(diagnostics);
    run.resume_from = std::move(snapshot).value();
    // Checked before the project is saved back, so that a wrong --optimiser leaves the run as it was.
    const bool cmaes_run = run.resume_from->cmaes.has_value();
    if (cmaes_run != (run.project.evolution.ga.optimiser == OptimiserKind::Cmaes)) {
      diagnostics.error({directory.generationFile().string(), 0, ""},
                        std::string("the generation was made by ") + (cmaes_run ? "CMA-ES" : "the GA") +
                            ", but the project asks for " + (cmaes_run ? "the GA" : "CMA-ES") +
                            " (evolution.optimiser must match the run)");
      return Result<PreparedRun>::failure(diagnostics);
    }
    diagnostics.append(trimLogAfterGeneration(directory.log(), run.resume_from->population.generation));
  }
  return compileAndSave(std::move(run), diagnostics);
}

RunnerOptions runnerOptionsFor(const PreparedRun& run, int threads) {
  RunnerOptions options;
  options.settings = run.project.evolution.ga;
  options.threads = threads;
  options.resume_from = run.resume_from;
  options.generation_file = run.directory.generationFile();
  options.log_file = run.directory.log();
  options.best_error_percent = [best = run.best](std::span<const double> genome) {
    return best->of(genome)->valuation.final_error_percent;
  };
  return options;
}

int resolvedThreadCount(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

SnapshotHook makeRunResultsWriter(const PreparedRun& run, int threads, RunSummaryListener on_written) {
  return [best = run.best, project = run.project, directory = run.directory, threads,
          on_written = std::move(on_written)](const EvolutionSnapshot& snapshot, bool finished) {
    auto written = writeRunResults(*best, project, snapshot, directory, threads, !finished);
    if (written && on_written) on_written(written.value(), snapshot, finished);
    return written.diagnostics();
  };
}

}  // namespace gac::evolution
