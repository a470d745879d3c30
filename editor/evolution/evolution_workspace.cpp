#include "editor/evolution/evolution_workspace.hpp"

#include <algorithm>

#include "core/evolution/run_session.hpp"
#include "core/evolution/trajectory_recorder.hpp"
#include "core/model/settings_validation.hpp"

namespace gac::editor {

EvolutionWorkspace::~EvolutionWorkspace() {
  if (runner_) runner_->requestStop();
  // Members go in reverse order: preview worker, runner (joins), problem.
}

bool EvolutionWorkspace::canStart() const {
  return !runner_ || status_.state == evolution::RunnerState::Finished || status_.state == evolution::RunnerState::Failed;
}

bool EvolutionWorkspace::running() const {
  return runner_ && (status_.state == evolution::RunnerState::Running || status_.state == evolution::RunnerState::Paused);
}

bool EvolutionWorkspace::start(const Project& project, const RunPlan& plan) {
  std::string& error = start_error_;
  error.clear();
  if (!canStart()) {
    error = "an evolution is still running: stop it first";
    return false;
  }
  if (!plan.resume) {
    Diagnostics problems = validateGaSettings(project.evolution.ga);
    if (problems.hasErrors()) {
      error = problems.toString();
      return false;
    }
    if (project.task.genomeLength() == 0) {
      error = "nothing to evolve: the task controls no joint (tick \"controlled\" on a hinge)";
      return false;
    }
  }
  // The same set-up as `gac evolve` (--resume): the run directory, its project as run.
  const evolution::RunDirectory directory{plan.directory};
  auto prepared = plan.resume ? evolution::prepareResumedRun(directory) : evolution::prepareNewRun(project, directory);
  if (!prepared) {
    error = prepared.diagnostics().toString();
    return false;
  }
  const evolution::PreparedRun& run = prepared.value();
  // The previous run's thread has ended (canStart); its preview may still be simulating.
  runner_.reset();
  adoptProblem(run.problem);
  run_directory_ = plan.directory;
  loaded_label_.clear();

  const int threads = evolution::resolvedThreadCount(run.project.evolution.ga.threads);
  evolution::RunnerOptions options = evolution::runnerOptionsFor(run, threads);
  options.record_best = evolution::makeTrajectoryRecorder(run.best);
  options.after_generation = evolution::makeRunResultsWriter(run, threads);
  options.nice_increment = kWorkerNiceIncrement;
  runner_ = std::make_unique<evolution::EvolutionRunner>(*problem_, std::move(options));

  status_ = {};
  snapshot_.reset();
  rates_ = {};
  clearShown();
  runner_->start();
  status_ = runner_->status();
  return true;
}

void EvolutionWorkspace::adoptProblem(std::shared_ptr<const fitness::AnimationProblem> problem) {
  if (preview_) retired_previews_.push_back(std::move(preview_));
  problem_ = std::move(problem);
  genes_ = describeGenes(problem_->model());
  term_names_ = problem_->termNames();
  preview_ = std::make_unique<PreviewSimulator>(problem_, kWorkerNiceIncrement);
}

void EvolutionWorkspace::clearShown() {
  shown_ = ShownIndividual::Best;
  shown_row_ = 0;
  shown_genome_.clear();
  shown_result_.reset();
  shown_trajectory_.reset();
  awaited_preview_ = 0;
  injected_count_ = 0;
  injected_genomes_.clear();
  locked_.clear();
  playback_.time = 0.0;
}

bool EvolutionWorkspace::playGenome(const Project& project, std::vector<double> genome, std::string label,
                                    std::filesystem::path run_directory) {
  start_error_.clear();
  if (!canStart()) {
    start_error_ = "an evolution is running: stop it first";
    return false;
  }
  auto problem = evolution::createRunProblem(project);
  if (!problem) {
    start_error_ = problem.diagnostics().toString();
    return false;
  }
  if (genome.size() != problem.value()->dimension()) {
    start_error_ = label + " has " + std::to_string(genome.size()) + " genes; the document's task needs " +
                   std::to_string(problem.value()->dimension());
    return false;
  }
  runner_.reset();
  status_ = {};
  snapshot_.reset();
  rates_ = {};
  adoptProblem(std::move(problem).value());
  clearShown();
  run_directory_ = std::move(run_directory);
  loaded_label_ = std::move(label);
  showGenome(ShownIndividual::Loaded, std::move(genome));
  return true;
}

bool EvolutionWorkspace::reset() {
  if (!canStart()) return false;
  runner_.reset();
  if (preview_) retired_previews_.push_back(std::move(preview_));
  problem_.reset();
  genes_.clear();
  term_names_.clear();
  status_ = {};
  snapshot_.reset();
  rates_ = {};
  start_error_.clear();
  run_directory_.clear();
  loaded_label_.clear();
  clearShown();
  return true;
}

void EvolutionWorkspace::pause() {
  if (runner_) runner_->pause();
}

void EvolutionWorkspace::resume() {
  if (runner_) runner_->resume();
}

void EvolutionWorkspace::stop() {
  if (runner_) runner_->requestStop();
}

void EvolutionWorkspace::update(double real_seconds) {
  if (runner_) {
    status_ = runner_->status();
    std::shared_ptr<const evolution::EvolutionSnapshot> newest = runner_->snapshot();
    if (newest && newest != snapshot_) {
      auto previous = std::move(snapshot_);
      snapshot_ = std::move(newest);
      if (previous && previous->stats.generation < snapshot_->stats.generation) {
        const ga::GenerationStats& before = previous->stats;
        const ga::GenerationStats& now = snapshot_->stats;
        double seconds = now.seconds - before.seconds;
        if (seconds > 0.0) {
          rates_.evaluations_per_second = static_cast<double>(now.evaluations - before.evaluations) / seconds;
          rates_.seconds_per_generation = seconds / (now.generation - before.generation);
        }
      }
      updateRates();
      if (shown_ == ShownIndividual::Best) adoptBest();
    }
  }
  std::erase_if(retired_previews_, [](const auto& preview) { return !preview->busy(); });
  if (preview_) {
    if (auto result = preview_->takeResult(); result && result->request == awaited_preview_) {
      awaited_preview_ = 0;
      shown_result_ = result->result;
      if (result->trajectory) {
        shown_trajectory_ = result->trajectory;
        ++animation_switches_;
      }
    }
  }
  playback_.advance(real_seconds, playbackDuration());
}

void EvolutionWorkspace::updateRates() {
  const ga::GenerationStats& stats = snapshot_->stats;
  if (rates_.evaluations_per_second == 0.0 && stats.seconds > 0.0)
    rates_.evaluations_per_second = static_cast<double>(stats.evaluations) / stats.seconds;
  int planned = snapshot_->settings.number_of_generations;
  if (rates_.seconds_per_generation > 0.0 && planned > 0)
    rates_.eta_seconds = std::max(0, planned - stats.generation) * rates_.seconds_per_generation;
}

void EvolutionWorkspace::adoptBest() {
  if (!snapshot_) return;
  if (snapshot_->best_trajectory != shown_trajectory_ && snapshot_->best_trajectory) {
    shown_trajectory_ = snapshot_->best_trajectory;
    ++animation_switches_;
  }
  shown_genome_ = snapshot_->best_genome;
  shown_result_ = snapshot_->best_result;
  awaited_preview_ = 0;
}

void EvolutionWorkspace::showBest() {
  shown_ = ShownIndividual::Best;
  adoptBest();
}

void EvolutionWorkspace::showPopulationRow(std::size_t row) {
  if (!snapshot_ || row >= snapshot_->population.size()) return;
  if (row == 0) {
    showBest();
    return;
  }
  shown_row_ = row;
  shown_result_ = ga::FitnessResult{snapshot_->population[row].fitness, snapshot_->population[row].terms};
  showGenome(ShownIndividual::PopulationRow, snapshot_->population[row].genome);
}

void EvolutionWorkspace::setGene(std::size_t index, double value) {
  if (index >= shown_genome_.size()) return;
  std::vector<double> genome = shown_genome_;
  genome[index] = std::clamp(value, 0.0, 1.0);
  shown_result_.reset();
  showGenome(ShownIndividual::Tweaked, std::move(genome));
}

void EvolutionWorkspace::showGenome(ShownIndividual kind, std::vector<double> genome) {
  shown_ = kind;
  shown_genome_ = genome;
  if (preview_) awaited_preview_ = preview_->request(std::move(genome));
}

void EvolutionWorkspace::injectShown() {
  if (!runner_ || shown_genome_.empty()) return;
  runner_->injectGenome(shown_genome_);
  injected_genomes_.push_back(shown_genome_);
  ++injected_count_;
}

bool EvolutionWorkspace::injected(const std::vector<double>& genome) const {
  return std::find(injected_genomes_.begin(), injected_genomes_.end(), genome) != injected_genomes_.end();
}

void EvolutionWorkspace::setGeneLocked(std::size_t index, bool locked) {
  if (!runner_ || index >= shown_genome_.size()) return;
  if (locked) {
    locked_[index] = shown_genome_[index];
    runner_->lockGene(index, shown_genome_[index]);
  } else {
    locked_.erase(index);
    runner_->unlockGene(index);
  }
}

void EvolutionWorkspace::updateSettings(const GaSettings& settings) {
  if (runner_ && running()) runner_->updateSettings(settings);
}

double EvolutionWorkspace::playbackDuration() const {
  return shown_trajectory_ ? trajectoryDuration(*shown_trajectory_) : 0.0;
}

}  // namespace gac::editor
