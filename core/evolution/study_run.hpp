#pragma once
// One run of `gac study`: `gac evolve`'s evolution into a run directory (run_session.hpp),
// ended by the GA's own stop, a wall-clock budget or an evaluation budget (both checked
// between generations), following the best individual's final error as it goes; then the
// best genome measured (study_measurement.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/evolution/run_directory.hpp"
#include "core/evolution/study_measurement.hpp"
#include "core/io/run_files.hpp"
#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::evolution {

/// The number of generations a study run asks of the GA: so many that a budget ends it.
inline constexpr int kStudyGenerations = 100000;

/// When a run ends besides the GA's own stop; either may be unset (no limit).
struct RunBudget {
  std::optional<double> seconds;           // stop after the generation that reached it
  std::optional<std::uint64_t> evaluations;  // stop after the generation that reached it (deterministic)
};

/// Why a run ended: the GA's own stop (good solution value, or its last generation), or a budget.
enum class RunEnd { GaFinished, TimeBudget, EvaluationBudget };
/// "ga finished", "time budget" or "evaluation budget".
std::string_view toString(RunEnd end);

/// The first generation after which the best individual's final error was below a threshold.
struct ThresholdCrossing {
  int generation = 0;
  std::uint64_t evaluations = 0;   // cumulative, at the end of that generation
  double seconds = 0.0;            // wall-clock, at the end of that generation
};

struct StudyRun {
  RunDirectory directory;
  io::RunSummary summary;                    // as written to summary.json
  RunEnd end = RunEnd::GaFinished;
  std::optional<ThresholdCrossing> below_1;  // final error < kSuccessErrorPercent
  std::optional<ThresholdCrossing> below_5;  // final error < kCloseErrorPercent
  GenomeMeasurement best;                    // the best genome simulated again
};

/// `project` with what a study run changes: the seed and kStudyGenerations.
Project studyProject(Project project, std::uint64_t seed);

/// Runs `project` (as given: see studyProject) into the new run directory `directory` on
/// `threads` threads (0 = every core) until the GA stops or `budget` is spent, then measures
/// the best genome. Fails, naming the directory, when it already holds a run.
Result<StudyRun> runStudyRun(Project project, const RunDirectory& directory, const RunBudget& budget, int threads);

}  // namespace gac::evolution
