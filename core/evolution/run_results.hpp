#pragma once
// What a finished (or stopped) run leaves behind: the best genome re-evaluated, its
// summary, and with Save_environment_at_last_frame its final physics state; and `gac
// replay`'s check that the files still give the same valuation.

#include <optional>
#include <string>
#include <vector>

#include "core/evolution/best_evaluation.hpp"
#include "core/evolution/evolution_snapshot.hpp"
#include "core/evolution/run_directory.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/run_files.hpp"
#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::evolution {

/// Writes best.genome.json, summary.json and, when the project asks for it, the best
/// individual's final environment state, from `best`'s evaluation of the snapshot's best genome
/// (simulated again unless `best` has just simulated it, e.g. for the final error).
Result<io::RunSummary> writeRunResults(BestEvaluation& best, const Project& project, const EvolutionSnapshot& snapshot,
                                       const RunDirectory& directory, int threads, bool interrupted);

/// `gac replay`: the best genome of a run directory evaluated again.
struct Replay {
  io::EvaluationReport report;   // what the evaluation gives now
  io::RunSummary summary;        // what summary.json says
  bool matches_summary = false;  // fitness and every term equal bit for bit
  std::string mismatch;          // the first difference, when not
};

/// Loads a run directory's project, best genome and summary and evaluates the genome.
Result<Replay> replayRun(const RunDirectory& directory);

/// Removes log lines of generations after `generation` (left by a run killed between
/// writing its log and its generation file); the header stays. Atomic.
Diagnostics trimLogAfterGeneration(const std::filesystem::path& log, int generation);

}  // namespace gac::evolution
