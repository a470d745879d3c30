#pragma once
// Setting up a run directory for EvolutionRunner, shared by `gac evolve` and the editor so
// that both write the same files the same way: a new run (the directory created, the project
// as run saved) or a run continued from its generation file; the problem with its start
// state; the runner options that keep the generation file and log.csv up to date; and a hook
// that rewrites best.genome.json and summary.json after every generation.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "core/evolution/best_evaluation.hpp"
#include "core/evolution/evolution_runner.hpp"
#include "core/evolution/run_directory.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/io/run_files.hpp"
#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::evolution {

/// A run directory ready for EvolutionRunner.
struct PreparedRun {
  RunDirectory directory;
  Project project;                                        // as run (saved in the directory)
  std::shared_ptr<const fitness::AnimationProblem> problem;
  std::optional<ga::GenerationSnapshot> resume_from;      // set when continuing a run
  // The best genome's simulation, shared by the runner's hooks and the result files (with
  // the final state when the project keeps it).
  std::shared_ptr<BestEvaluation> best;
};

/// Makes the project's environment file absolute against `base` (the project's folder), so
/// that the run directory's copy of the project works from anywhere.
void makeEnvironmentFileAbsolute(Project& project, const std::filesystem::path& base);

/// Compiles `project` with its start state (Load_environment) into the problem a run evolves.
Result<std::shared_ptr<const fitness::AnimationProblem>> createRunProblem(const Project& project);

/// A new run in `directory`: refuses a directory that already holds one, creates it and
/// writes the project as run.
Result<PreparedRun> prepareNewRun(Project project, const RunDirectory& directory);

/// Continues the run in `directory`: its project (changed by `adjust`, if given, before it is
/// saved back), its generation file (if any) and its log trimmed to that generation.
Result<PreparedRun> prepareResumedRun(const RunDirectory& directory,
                                      const std::function<void(Project&)>& adjust = {});

/// Runner options that keep the directory's generation file and log.csv up to date, and
/// measure the best's final error (for the good-solution stop and the reports) with run.best.
RunnerOptions runnerOptionsFor(const PreparedRun& run, int threads);

/// Every core when `threads` is 0.
int resolvedThreadCount(int threads);

/// Told, on the runner thread, about the summary makeRunResultsWriter has just written for a
/// generation (e.g. to follow the best individual's final error or to end the run on a budget).
using RunSummaryListener =
    std::function<void(const io::RunSummary& summary, const EvolutionSnapshot& snapshot, bool finished)>;

/// Runner hook: rewrites best.genome.json and summary.json (writeRunResults with run.best) after
/// every generation, marking the summary interrupted until the GA has finished. `threads` is what
/// summary.json reports; `on_written`, if given, gets each summary once it is written.
SnapshotHook makeRunResultsWriter(const PreparedRun& run, int threads, RunSummaryListener on_written = {});

}  // namespace gac::evolution
