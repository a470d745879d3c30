#pragma once
// The real-coded genetic algorithm of the thesis (sections 2.3, 3.3), driven one
// generation at a time so that a background runner can apply commands (inject a genome,
// lock genes, change settings, stop) between generations.
//
// Not thread-safe except requestStop(): one thread drives it; observers are called on it.

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/ga/optimiser.hpp"
#include "core/ga/population.hpp"
#include "core/ga/problem.hpp"
#include "core/ga/run_progress.hpp"
#include "core/ga/worker_pool.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

class GeneticAlgorithm : public Optimiser {
 public:
  /// An algorithm for problem (which must outlive it) with thread_count workers (0 = every
  /// core). Throws std::invalid_argument if validateGaSettings(settings) finds errors.
  GeneticAlgorithm(const Problem& problem, const GaSettings& settings, int thread_count);

  /// Adds an observer (not owned; must outlive the algorithm's use of it).
  void addObserver(GenerationObserver& observer) override;

  /// Generation 1: number_of_individuals * first_generation_factor random individuals,
  /// evaluated and sorted; notifies observers.
  void initialise() override;
  /// Continues from a saved state instead of initialise() (thesis load_generation): the
  /// run then uses the snapshot's seed, counters and locked genes. Errors if the snapshot
  /// does not fit the problem; a warning if it was made with other settings. Observers are
  /// not notified (the generation is not new).
  Diagnostics loadGeneration(const GenerationSnapshot& snapshot) override;

  /// Makes and evaluates the next generation: elitism, discarded -> random, the rest bred
  /// gene by gene by mutation or crossover; notifies observers. Needs a population.
  void step() override;

  /// The current generation, best first.
  const Population& population() const override { return population_; }
  /// The current best (elitism keeps it unless selection_rate is 0).
  const Individual& best() const override { return population_.best(); }
  /// Statistics of the current generation.
  const GenerationStats& stats() const override { return stats_; }
  /// True once a stop is requested, number_of_generations is reached or the best fitness is
  /// at most good_solution_value (false before there is a population).
  bool isFinished() const override;
  /// Asks run() to stop after the generation in progress; safe from any thread.
  void requestStop() override { stop_requested_ = true; }
  bool stopRequested() const { return stop_requested_; }

  /// Evaluates genome and puts it in place of the current worst individual. Genes are
  /// clamped into [0,1]; an error if its length is not the problem's dimension.
  Diagnostics injectGenome(std::span<const double> genome) override;
  /// Holds gene index at value (clamped into [0,1]) in every individual from the next
  /// generation on (elites included): it is never mutated or crossed.
  void lockGene(std::size_t index, double value) override;
  /// Releases a locked gene.
  void unlockGene(std::size_t index) override;
  /// Locked genes, ascending index.
  std::vector<LockedGene> lockedGenes() const override;

  /// New settings, used from the next generation (the run's seed never changes). Errors
  /// (and no change) if they are invalid.
  Diagnostics updateSettings(const GaSettings& settings) override;
  const GaSettings& settings() const override { return settings_; }
  /// The seed every random draw of this run derives from.
  std::uint64_t seed() const { return run_.seed; }

  /// Everything needed to continue the run later (the generation file's content).
  GenerationSnapshot snapshot() const override;

 private:
  std::vector<double> randomGenome(int generation, std::size_t individual) const;
  std::vector<double> breedChild(int generation, std::size_t child, double mutation_probability,
                                 const std::vector<std::size_t>& elite) const;
  bool applyLocks(std::vector<double>& genome) const;
  void evaluate(std::vector<Individual>& individuals, const std::vector<std::size_t>& which);
  void finishGeneration();
  /// The current generation's statistics, at `seconds` of the run.
  void fillStats(double seconds);

  const Problem& problem_;
  GaSettings settings_;
  RunProgress run_;
  WorkerPool pool_;
  std::vector<GenerationObserver*> observers_;
  Population population_;
  GenerationStats stats_;
  std::atomic<bool> stop_requested_ = false;
};

}  // namespace gac::ga
