#pragma once
// The editor's side of an evolution: the run (EvolutionRunner on its background thread and
// its worker pool), a preview worker that re-simulates single genomes, and what the UI shows
// of them: the individual being played, its genes as the user tweaked them, the playback
// clock, live rates. The UI thread only ever takes short locks here: update() fetches the
// newest snapshot and preview result, it never waits for a generation or a simulation.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/evolution/evolution_runner.hpp"
#include "core/evolution/evolution_snapshot.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/model/project.hpp"
#include "editor/evolution/gene_layout.hpp"
#include "editor/evolution/preview_simulator.hpp"
#include "editor/evolution/trajectory_playback.hpp"

namespace gac::editor {

/// Which individual the viewport plays.
enum class ShownIndividual {
  Best,           // the run's best; follows it when a better one appears
  PopulationRow,  // a row of the population table, re-simulated by the preview worker
  Tweaked,        // a genome the user changed with the gene sliders
  Loaded,         // a genome from the document (its kept animation) or from a run directory
};

/// Where a run writes its run directory (see core/evolution/run_session.hpp).
struct RunPlan {
  std::filesystem::path directory;
  bool resume = false;  // continue the run in `directory` from its generation file
};

/// The run's speed as the panel reports it.
struct EvolutionRates {
  double evaluations_per_second = 0.0;
  double seconds_per_generation = 0.0;
  std::optional<double> eta_seconds;  // until number_of_generations; none before it is known
};

class EvolutionWorkspace {
 public:
  /// How much nicer than the UI thread the GA workers and the preview worker run.
  static constexpr int kWorkerNiceIncrement = 10;

  EvolutionWorkspace() = default;
  /// Stops a run in progress and waits for its generation to end (only at exit).
  ~EvolutionWorkspace();
  EvolutionWorkspace(const EvolutionWorkspace&) = delete;
  EvolutionWorkspace& operator=(const EvolutionWorkspace&) = delete;

  /// Compiles `project` and starts evolving it in the background, writing `plan`'s run
  /// directory after every generation (or continues the run there, evolving its project);
  /// false (with every problem in startError()) if it cannot be evolved, or if !canStart().
  bool start(const Project& project, const RunPlan& plan);
  /// The run directory of the current or last run, or of the run opened ("" before any).
  const std::filesystem::path& runDirectory() const { return run_directory_; }
  /// Plays `genome` of `project` without a run, described as `label` ("the kept animation");
  /// `run_directory`, if not empty, is what Continue resumes. False (startError()) if it
  /// cannot be played or a run is going.
  bool playGenome(const Project& project, std::vector<double> genome, std::string label,
                  std::filesystem::path run_directory = {});
  /// What playGenome() plays, in words.
  const std::string& loadedLabel() const { return loaded_label_; }
  /// Forgets the run and the shown individual (a new document); false while a run is going.
  bool reset();
  /// Why the last start() failed ("" if it did not).
  const std::string& startError() const { return start_error_; }
  /// Records why a start was refused before start() was called (the document has errors).
  void refuseStart(std::string reason) { start_error_ = std::move(reason); }
  /// No run, or the last one has ended (starting again never waits for a thread).
  bool canStart() const;
  bool hasRun() const { return runner_ != nullptr; }
  void pause();
  void resume();
  /// Ends the run after the generation in progress (returns at once).
  void stop();

  /// Once per frame on the UI thread: the newest snapshot and preview, the playback clock.
  void update(double real_seconds);

  const evolution::RunnerStatus& status() const { return status_; }
  /// Started and not ended (running, or paused between generations).
  bool running() const;
  bool paused() const { return status_.state == evolution::RunnerState::Paused; }
  /// The newest snapshot fetched by update() (null before the first generation).
  const evolution::EvolutionSnapshot* snapshot() const { return snapshot_.get(); }
  const EvolutionRates& rates() const { return rates_; }
  /// The genes of the running problem (empty without a run).
  const std::vector<GeneInfo>& genes() const { return genes_; }
  const std::vector<std::string>& termNames() const { return term_names_; }

  // --- the individual the viewport plays ---
  ShownIndividual shown() const { return shown_; }
  /// The population row being played (ShownIndividual::PopulationRow).
  std::size_t shownRow() const { return shown_row_; }
  const std::vector<double>& shownGenome() const { return shown_genome_; }
  /// Its valuation, once known (a tweaked genome's arrives with its preview).
  const std::optional<ga::FitnessResult>& shownResult() const { return shown_result_; }
  const std::shared_ptr<const sim::Trajectory>& shownTrajectory() const { return shown_trajectory_; }
  /// A re-simulation of the shown genome is on its way.
  bool previewPending() const { return awaited_preview_ != 0; }
  /// How many times the played animation changed (a new best, a row, a tweak).
  int animationSwitches() const { return animation_switches_; }

  /// Plays the run's best individual and follows it from now on.
  void showBest();
  /// Plays a row of the current population (re-simulated on the preview worker).
  void showPopulationRow(std::size_t row);
  /// Changes one gene (in [0,1]) of the shown genome and re-simulates it on the preview worker.
  void setGene(std::size_t index, double value);

  // --- steering the run ---
  /// Hands the shown genome to the runner, which puts it in place of the worst individual.
  void injectShown();
  int injectedCount() const { return injected_count_; }
  /// Whether `genome` is one this run was handed by injectShown() (marked in the population).
  bool injected(const std::vector<double>& genome) const;
  /// Holds gene `index` at its value in the shown genome from the next generation on, or
  /// releases it.
  void setGeneLocked(std::size_t index, bool locked);
  bool geneLocked(std::size_t index) const { return locked_.contains(index); }
  /// Gene index -> value, as sent to the runner.
  const std::map<std::size_t, double>& lockedGenes() const { return locked_; }
  /// New GA settings from the next generation on.
  void updateSettings(const GaSettings& settings);

  PlaybackClock& playback() { return playback_; }
  const PlaybackClock& playback() const { return playback_; }
  /// Seconds of the shown animation (0 without one).
  double playbackDuration() const;

 private:
  void showGenome(ShownIndividual kind, std::vector<double> genome);
  // Makes `problem` the one the panel and the preview worker use (no run going).
  void adoptProblem(std::shared_ptr<const fitness::AnimationProblem> problem);
  // Forgets what was shown and steered.
  void clearShown();
  void adoptBest();
  void updateRates();

  // Destroyed in reverse: the runner and the preview worker go before the problem they use.
  std::shared_ptr<const fitness::AnimationProblem> problem_;
  std::unique_ptr<evolution::EvolutionRunner> runner_;
  std::unique_ptr<PreviewSimulator> preview_;
  // Previews of earlier runs still simulating: dropped once idle, so Start never waits.
  std::vector<std::unique_ptr<PreviewSimulator>> retired_previews_;
  std::vector<GeneInfo> genes_;
  std::vector<std::string> term_names_;
  std::string start_error_;
  std::filesystem::path run_directory_;
  std::string loaded_label_;

  evolution::RunnerStatus status_;
  std::shared_ptr<const evolution::EvolutionSnapshot> snapshot_;
  EvolutionRates rates_;

  ShownIndividual shown_ = ShownIndividual::Best;
  std::size_t shown_row_ = 0;
  std::vector<double> shown_genome_;
  std::optional<ga::FitnessResult> shown_result_;
  std::shared_ptr<const sim::Trajectory> shown_trajectory_;
  std::uint64_t awaited_preview_ = 0;  // 0: none
  int animation_switches_ = 0;

  int injected_count_ = 0;
  std::vector<std::vector<double>> injected_genomes_;
  std::map<std::size_t, double> locked_;
  PlaybackClock playback_;
};

}  // namespace gac::editor
