#pragma once
// Runs an optimiser (the GA or CMA-ES, GaSettings::optimiser) on a background thread (ARCHITECTURE.md, "Threads"): start,
// pause, resume, requestStop, status(); publishes an immutable EvolutionSnapshot after every
// generation; applies commands (inject a genome, lock genes, change settings) between
// generations; rethrows the worker's errors to whoever waits for it.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "core/evolution/evolution_snapshot.hpp"
#include "core/evolution/run_ending.hpp"
#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/ga/problem.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::evolution {

/// Records the best individual's animation for the snapshot (runs on the runner thread).
using BestRecorder = std::function<std::shared_ptr<const sim::Trajectory>(std::span<const double> genome)>;

/// The best individual's final error in percent (none without a final target); runs on the
/// runner thread, once per new best genome.
using BestErrorMeasure = std::function<std::optional<double>(std::span<const double> genome)>;

/// Told about each generation's snapshot once published (runs on the runner thread);
/// `finished`: the GA has run its course. Problems it returns show in RunnerStatus::file_errors.
using SnapshotHook = std::function<Diagnostics(const EvolutionSnapshot& snapshot, bool finished)>;

struct RunnerOptions {
  GaSettings settings;
  int threads = 0;                               // 0 = every core
  std::optional<ga::GenerationSnapshot> resume_from;  // continue this run instead of starting anew
  std::optional<std::filesystem::path> generation_file;  // rewritten atomically after every generation
  std::optional<std::filesystem::path> log_file;         // CSV, one line per generation
  std::vector<ga::GenerationObserver*> observers;  // called on the runner thread; not owned
  BestRecorder record_best;                      // optional
  BestErrorMeasure best_error_percent;           // optional; needed for GaSettings::good_solution_error_percent
  SnapshotHook after_generation;                 // optional, e.g. makeRunResultsWriter
  int nice_increment = 0;                        // > 0: the workers run this much nicer than the UI
};

enum class RunnerState { NotStarted, Running, Paused, Finished, Failed };

struct RunnerStatus {
  RunnerState state = RunnerState::NotStarted;
  int generation = 0;                            // latest finished generation
  bool stop_requested = false;
  std::string error;                             // Failed: what the worker threw
  std::string command_errors;                    // problems of rejected commands, latest last
  std::string warnings;                          // e.g. resuming with other settings than the file's
  std::string file_errors;                       // problems the after_generation hook reported, latest
  std::optional<RunEnding> ending;                  // Finished: why
};

class EvolutionRunner {
 public:
  /// A runner for `problem` (which must outlive it); nothing runs before start().
  EvolutionRunner(const ga::Problem& problem, RunnerOptions options);
  /// Stops the run after the generation in progress and waits for it.
  ~EvolutionRunner();
  EvolutionRunner(const EvolutionRunner&) = delete;
  EvolutionRunner& operator=(const EvolutionRunner&) = delete;

  /// Starts the background thread (once).
  void start();
  /// Holds the run after the generation in progress until resume().
  void pause();
  void resume();
  /// Ends the run after the generation in progress (everything written); any thread.
  void requestStop();
  /// Blocks until the run has ended; rethrows the worker's error, if any.
  void wait();

  RunnerStatus status() const;
  /// The latest published snapshot (null before the first generation is evaluated).
  std::shared_ptr<const EvolutionSnapshot> snapshot() const;
  /// Blocks until a snapshot newer than `generation` exists or the run ended; returns it.
  std::shared_ptr<const EvolutionSnapshot> waitForGeneration(int generation) const;

  // Commands, applied in order between generations.
  /// The GA: evaluates `genome` and puts it in place of the worst individual. CMA-ES: puts it
  /// into the next generation's sample.
  void injectGenome(std::vector<double> genome);
  /// Holds gene `index` at `value` from the next generation on.
  void lockGene(std::size_t index, double value);
  void unlockGene(std::size_t index);
  /// New settings from the next generation on (the seed and the optimiser never change).
  void updateSettings(GaSettings settings);

 private:
  struct Inject { std::vector<double> genome; };
  struct Lock { std::size_t index; double value; };
  struct Unlock { std::size_t index; };
  struct Settings { GaSettings settings; };
  using Command = std::variant<Inject, Lock, Unlock, Settings>;
  class Session;

  void threadMain();
  void push(Command command);
  // Waits while paused; false when a stop was requested.
  bool waitWhilePaused();
  std::deque<Command> takeCommands();
  void publish(std::shared_ptr<const EvolutionSnapshot> snapshot);
  void noteCommandErrors(const std::string& errors);
  // Publishes a generation's snapshot and hands it to the after_generation hook.
  void publishGeneration(const std::shared_ptr<const EvolutionSnapshot>& snapshot, bool finished);

  const ga::Problem& problem_;
  RunnerOptions options_;
  std::thread thread_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  RunnerState state_ = RunnerState::NotStarted;
  bool pause_requested_ = false;
  bool stop_requested_ = false;
  std::deque<Command> commands_;
  std::shared_ptr<const EvolutionSnapshot> snapshot_;
  std::exception_ptr error_;
  std::string error_message_;
  std::string command_errors_;
  std::string warnings_;
  std::string file_errors_;
  std::optional<RunEnding> ending_;
};

}  // namespace gac::evolution
