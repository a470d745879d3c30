#include "core/evolution/study_run.hpp"

#include <exception>
#include <mutex>
#include <utility>

#include "core/evolution/evolution_runner.hpp"
#include "core/evolution/run_session.hpp"

namespace gac::evolution {

namespace {

// Follows a run generation by generation (on the runner thread) and ends it on the budget.
class BudgetWatch {
 public:
  explicit BudgetWatch(const RunBudget& budget) : budget_(budget) {}

  void attach(EvolutionRunner& runner) { runner_ = &runner; }

  void onSummary(const io::RunSummary& summary, const EvolutionSnapshot& snapshot, bool finished) {
    std::lock_guard lock(mutex_);
    const ThresholdCrossing now{snapshot.stats.generation, snapshot.stats.evaluations, snapshot.stats.seconds};
    if (summary.final_error_percent) {
      if (!below_1_ && *summary.final_error_percent < kSuccessErrorPercent) below_1_ = now;
      if (!below_5_ && *summary.final_error_percent < kCloseErrorPercent) below_5_ = now;
    }
    if (finished) return;
    if (budget_.evaluations && snapshot.stats.evaluations >= *budget_.evaluations) end_ = RunEnd::EvaluationBudget;
    else if (budget_.seconds && snapshot.stats.seconds >= *budget_.seconds) end_ = RunEnd::TimeBudget;
    else return;
    if (runner_) runner_->requestStop();
  }

  // The results could not be written: no point going on.
  void onWriteFailure() {
    std::lock_guard lock(mutex_);
    if (runner_) runner_->requestStop();
  }

  RunEnd end() const {
    std::lock_guard lock(mutex_);
    return end_;
  }
  std::optional<ThresholdCrossing> below1() const {
    std::lock_guard lock(mutex_);
    return below_1_;
  }
  std::optional<ThresholdCrossing> below5() const {
    std::lock_guard lock(mutex_);
    return below_5_;
  }

 private:
  RunBudget budget_;
  EvolutionRunner* runner_ = nullptr;  // set before the runner starts
  mutable std::mutex mutex_;
  RunEnd end_ = RunEnd::GaFinished;
  std::optional<ThresholdCrossing> below_1_;
  std::optional<ThresholdCrossing> below_5_;
};

}  // namespace

std::string_view toString(RunEnd end) {
  switch (end) {
    case RunEnd::GaFinished: return "ga finished";
    case RunEnd::TimeBudget: return "time budget";
    case RunEnd::EvaluationBudget: return "evaluation budget";
  }
  return "?";
}

Project studyProject(Project project, std::uint64_t seed) {
  project.evolution.ga.seed = seed;
  project.evolution.ga.number_of_generations = kStudyGenerations;
  return project;
}

Result<StudyRun> runStudyRun(Project project, const RunDirectory& directory, const RunBudget& budget, int threads) {
  auto prepared = prepareNewRun(std::move(project), directory);
  Diagnostics diagnostics = prepared.diagnostics();
  if (!prepared) return Result<StudyRun>::failure(diagnostics);
  const PreparedRun& run = prepared.value();
  const int thread_count = resolvedThreadCount(threads);

  BudgetWatch watch(budget);
  RunnerOptions options = runnerOptionsFor(run, thread_count);
  SnapshotHook write_results = makeRunResultsWriter(
      run, thread_count, [&watch](const io::RunSummary& summary, const EvolutionSnapshot& snapshot, bool finished) {
        watch.onSummary(summary, snapshot, finished);
      });
  options.after_generation = [&watch, write_results](const EvolutionSnapshot& snapshot, bool finished) {
    Diagnostics problems = write_results(snapshot, finished);
    if (problems.hasErrors()) watch.onWriteFailure();
    return problems;
  };
  EvolutionRunner runner(*run.problem, std::move(options));
  watch.attach(runner);
  runner.start();
  try {
    runner.wait();
  } catch (const std::exception& failure) {
    diagnostics.error({directory.root.string(), 0, ""}, std::string("the run failed: ") + failure.what());
    return Result<StudyRun>::failure(diagnostics);
  }
  const RunnerStatus status = runner.status();
  if (!status.file_errors.empty()) {
    diagnostics.error({directory.root.string(), 0, ""}, "cannot write the run's results: " + status.file_errors);
    return Result<StudyRun>::failure(diagnostics);
  }
  const auto snapshot = runner.snapshot();
  if (!snapshot) {
    diagnostics.error({directory.root.string(), 0, ""}, "the run ended before its first generation");
    return Result<StudyRun>::failure(diagnostics);
  }
  // summary.json as the hook last wrote it, read back so that the numbers are the file's.
  auto summary = io::readRunSummary(directory.summary());
  diagnostics.append(summary.diagnostics());
  if (!summary) return Result<StudyRun>::failure(diagnostics);

  StudyRun result;
  result.directory = directory;
  result.summary = std::move(summary).value();
  result.end = watch.end();
  result.below_1 = watch.below1();
  result.below_5 = watch.below5();
  result.best = measureGenome(*run.problem, snapshot->best_genome);
  if (result.best.final_error_percent != result.summary.final_error_percent)
    diagnostics.warning({directory.summary().string(), 0, "final_error_percent"},
                        "simulating the best genome again gave another final error (the simulation is not "
                        "deterministic)");
  return Result<StudyRun>(std::move(result), diagnostics);
}

}  // namespace gac::evolution
