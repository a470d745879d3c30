#include "core/evolution/evolution_runner.hpp"

#include <optional>
#include <stdexcept>
#include <utility>

#include "core/evolution/thread_priority.hpp"
#include "core/ga/optimiser.hpp"
#include "core/io/csv_log.hpp"
#include "core/io/generation_file.hpp"

namespace gac::evolution {

// Builds the snapshots of one run: keeps the history and the best individual's recording.
class EvolutionRunner::Session {
 public:
  Session(const ga::Problem& problem, const BestRecorder& recorder, const BestErrorMeasure& error_measure)
      : term_names_(problem.termNames()),
        recorder_(recorder),
        error_measure_(error_measure),
        history_(std::make_shared<EvolutionHistory>()) {}

  std::shared_ptr<const EvolutionSnapshot> makeSnapshot(const ga::Optimiser& algorithm) {
    const ga::Population& population = algorithm.population();
    auto snapshot = std::make_shared<EvolutionSnapshot>();
    snapshot->stats = algorithm.stats();
    snapshot->term_names = term_names_;
    snapshot->best_genome = algorithm.best().genome;
    snapshot->best_result = algorithm.best().result;
    if (recorder_ && (!best_trajectory_ || recorded_genome_ != snapshot->best_genome)) {
      best_trajectory_ = recorder_(snapshot->best_genome);
      recorded_genome_ = snapshot->best_genome;
    }
    snapshot->best_trajectory = best_trajectory_;
    if (error_measure_ && (!error_measured_ || measured_genome_ != snapshot->best_genome)) {
      best_error_percent_ = error_measure_(snapshot->best_genome);
      measured_genome_ = snapshot->best_genome;
      error_measured_ = true;
    }
    snapshot->best_error_percent = best_error_percent_;
    if (history_->generation.empty() || history_->generation.back() != snapshot->stats.generation) {
      // Copy on write: earlier snapshots keep the history they were published with.
      auto history = std::make_shared<EvolutionHistory>(*history_);
      history->generation.push_back(snapshot->stats.generation);
      history->best_fitness.push_back(snapshot->stats.best);
      history->mean_fitness.push_back(snapshot->stats.mean);
      history->mutation_probability.push_back(snapshot->stats.mutation_probability);
      history->sigma.push_back(snapshot->stats.sigma);
      history->best_genome.push_back(snapshot->best_genome);
      history_ = std::move(history);
    }
    snapshot->history = history_;
    snapshot->population.reserve(population.individuals.size());
    for (const auto& individual : population.individuals)
      snapshot->population.push_back({individual.result.fitness, individual.result.terms, individual.genome});
    snapshot->locked_genes = algorithm.lockedGenes();
    snapshot->settings = algorithm.settings();
    return snapshot;
  }

 private:
  std::vector<std::string> term_names_;
  const BestRecorder& recorder_;
  const BestErrorMeasure& error_measure_;
  std::optional<double> best_error_percent_;
  std::vector<double> measured_genome_;
  bool error_measured_ = false;
  std::shared_ptr<const EvolutionHistory> history_;
  std::shared_ptr<const sim::Trajectory> best_trajectory_;
  std::vector<double> recorded_genome_;
};

EvolutionRunner::EvolutionRunner(const ga::Problem& problem, RunnerOptions options)
    : problem_(problem), options_(std::move(options)) {}

EvolutionRunner::~EvolutionRunner() {
  requestStop();
  if (thread_.joinable()) thread_.join();
}

void EvolutionRunner::start() {
  std::lock_guard lock(mutex_);
  if (state_ != RunnerState::NotStarted) throw std::logic_error("EvolutionRunner::start called twice");
  state_ = RunnerState::Running;
  thread_ = std::thread([this] { threadMain(); });
}

void EvolutionRunner::pause() {
  std::lock_guard lock(mutex_);
  pause_requested_ = true;
}

void EvolutionRunner::resume() {
  {
    std::lock_guard lock(mutex_);
    pause_requested_ = false;
  }
  changed_.notify_all();
}

void EvolutionRunner::requestStop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  changed_.notify_all();
}

void EvolutionRunner::wait() {
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

RunnerStatus EvolutionRunner::status() const {
  std::lock_guard lock(mutex_);
  RunnerStatus status;
  status.state = state_;
  status.generation = snapshot_ ? snapshot_->stats.generation : 0;
  status.stop_requested = stop_requested_;
  status.error = error_message_;
  status.command_errors = command_errors_;
  status.warnings = warnings_;
  status.file_errors = file_errors_;
  status.ending = ending_;
  return status;
}

std::shared_ptr<const EvolutionSnapshot> EvolutionRunner::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

std::shared_ptr<const EvolutionSnapshot> EvolutionRunner::waitForGeneration(int generation) const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] {
    return (snapshot_ && snapshot_->stats.generation > generation) || state_ == RunnerState::Finished ||
           state_ == RunnerState::Failed || state_ == RunnerState::NotStarted;
  });
  return snapshot_;
}

void EvolutionRunner::injectGenome(std::vector<double> genome) { push(Inject{std::move(genome)}); }
void EvolutionRunner::lockGene(std::size_t index, double value) { push(Lock{index, value}); }
void EvolutionRunner::unlockGene(std::size_t index) { push(Unlock{index}); }
void EvolutionRunner::updateSettings(GaSettings settings) { push(Settings{std::move(settings)}); }

void EvolutionRunner::push(Command command) {
  {
    std::lock_guard lock(mutex_);
    commands_.push_back(std::move(command));
  }
  changed_.notify_all();
}

std::deque<EvolutionRunner::Command> EvolutionRunner::takeCommands() {
  std::lock_guard lock(mutex_);
  return std::exchange(commands_, {});
}

void EvolutionRunner::publish(std::shared_ptr<const EvolutionSnapshot> snapshot) {
  {
    std::lock_guard lock(mutex_);
    snapshot_ = std::move(snapshot);
  }
  changed_.notify_all();
}

void EvolutionRunner::publishGeneration(const std::shared_ptr<const EvolutionSnapshot>& snapshot, bool finished) {
  publish(snapshot);
  if (!options_.after_generation) return;
  const Diagnostics problems = options_.after_generation(*snapshot, finished);
  std::lock_guard lock(mutex_);
  file_errors_ = problems.hasErrors() ? problems.toString() : "";
}

void EvolutionRunner::noteCommandErrors(const std::string& errors) {
  std::lock_guard lock(mutex_);
  command_errors_ = errors;
}

bool EvolutionRunner::waitWhilePaused() {
  std::unique_lock lock(mutex_);
  if (pause_requested_ && !stop_requested_ && commands_.empty()) {
    state_ = RunnerState::Paused;
    lock.unlock();
    changed_.notify_all();
    lock.lock();
    changed_.wait(lock, [&] { return !pause_requested_ || stop_requested_ || !commands_.empty(); });
  }
  if (stop_requested_) return false;
  if (pause_requested_) return true;  // woken for commands; still paused afterwards
  state_ = RunnerState::Running;
  return true;
}

void EvolutionRunner::threadMain() {
  try {
    if (options_.nice_increment > 0) lowerCurrentThreadPriority(options_.nice_increment);
    // Made here so that the worker threads inherit this thread's priority.
    const std::unique_ptr<ga::Optimiser> optimiser = ga::makeOptimiser(problem_, options_.settings, options_.threads);
    ga::Optimiser& algorithm = *optimiser;
    std::optional<io::CsvLogObserver> log;
    std::optional<io::GenerationFileObserver> generation_file;
    if (options_.log_file) algorithm.addObserver(log.emplace(*options_.log_file, options_.settings.optimiser));
    if (options_.generation_file) algorithm.addObserver(generation_file.emplace(*options_.generation_file, algorithm));
    for (ga::GenerationObserver* observer : options_.observers) algorithm.addObserver(*observer);

    if (options_.resume_from) {
      const Diagnostics loaded = algorithm.loadGeneration(*options_.resume_from);
      if (loaded.hasErrors()) throw std::runtime_error(loaded.toString());
      std::lock_guard lock(mutex_);
      warnings_ = loaded.toString();
    } else {
      algorithm.initialise();
    }
    Session session(problem_, options_.record_best, options_.best_error_percent);
    // Finished: the optimiser's own stops, or the best's final error is good enough.
    auto finished = [&](const EvolutionSnapshot& snapshot) {
      return algorithm.isFinished() || goodByError(snapshot.best_error_percent, algorithm.settings());
    };
    std::shared_ptr<const EvolutionSnapshot> latest = session.makeSnapshot(algorithm);
    publishGeneration(latest, finished(*latest));
    while (true) {
      auto commands = takeCommands();
      if (!commands.empty()) {
        Diagnostics problems;
        for (auto& command : commands) {
          if (auto* inject = std::get_if<Inject>(&command)) problems.append(algorithm.injectGenome(inject->genome));
          if (auto* lock = std::get_if<Lock>(&command)) algorithm.lockGene(lock->index, lock->value);
          if (auto* unlock = std::get_if<Unlock>(&command)) algorithm.unlockGene(unlock->index);
          if (auto* settings = std::get_if<Settings>(&command))
            problems.append(algorithm.updateSettings(settings->settings));
        }
        if (problems.hasErrors()) noteCommandErrors(problems.toString());
        latest = session.makeSnapshot(algorithm);
        publish(latest);
      }
      if (!waitWhilePaused()) break;
      {
        std::lock_guard lock(mutex_);
        if (pause_requested_ || !commands_.empty()) continue;  // more commands, or still paused
      }
      if (finished(*latest)) break;
      algorithm.step();
      latest = session.makeSnapshot(algorithm);
      publishGeneration(latest, finished(*latest));
    }
    std::lock_guard lock(mutex_);
    RunEnding end;
    end.generation = latest->stats.generation;
    end.best_fitness = latest->best_result.fitness;
    end.final_error_percent = latest->best_error_percent;
    end.settings = algorithm.settings();
    end.reason = runEndReason(finished(*latest), stop_requested_, end.generation, end.best_fitness,
                              end.final_error_percent, end.settings);
    ending_ = end;
    state_ = RunnerState::Finished;
  } catch (const std::exception& error) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    error_message_ = error.what();
    state_ = RunnerState::Failed;
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    error_message_ = "unknown error";
    state_ = RunnerState::Failed;
  }
  changed_.notify_all();
}

}  // namespace gac::evolution
