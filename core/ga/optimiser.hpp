#pragma once
// What EvolutionRunner, `gac bench-ga` and the editor drive: an optimiser over genomes in
// [0,1]^n, one generation at a time, with commands (inject a genome, lock genes, change
// settings, stop) between generations and its whole state in a GenerationSnapshot. The
// thesis' GA (GeneticAlgorithm) and CMA-ES (CmaesOptimiser) are the two.
//
// Not thread-safe except requestStop(): one thread drives it; observers are called on it.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/ga/population.hpp"
#include "core/ga/problem.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

class Optimiser {
 public:
  virtual ~Optimiser() = default;

  /// Adds an observer (not owned; must outlive the optimiser's use of it).
  virtual void addObserver(GenerationObserver& observer) = 0;
  /// Makes, evaluates and reports generation 1.
  virtual void initialise() = 0;
  /// Continues from a saved state instead of initialise() (nothing is reported). Errors if
  /// the snapshot does not fit the problem or this optimiser; a warning for other settings.
  virtual Diagnostics loadGeneration(const GenerationSnapshot& snapshot) = 0;
  /// Makes, evaluates and reports the next generation. Needs a population.
  virtual void step() = 0;
  /// initialise() if there is no population yet, then step() until isFinished().
  void run() {
    if (population().empty()) initialise();
    while (!isFinished()) step();
  }

  /// The current generation, best first.
  virtual const Population& population() const = 0;
  /// The best individual of the run so far (the GA: its current best, kept by elitism).
  virtual const Individual& best() const = 0;
  /// Statistics of the current generation.
  virtual const GenerationStats& stats() const = 0;
  /// True once a stop is requested, number_of_generations is reached, the best fitness is at
  /// most good_solution_value, or the optimiser has nothing left to try.
  virtual bool isFinished() const = 0;
  /// Asks run() to stop after the generation in progress; safe from any thread.
  virtual void requestStop() = 0;

  /// Hands a genome (clamped into [0,1]) to the search; an error if its length is wrong.
  virtual Diagnostics injectGenome(std::span<const double> genome) = 0;
  /// Holds gene index at value (clamped into [0,1]) in every genome evaluated from the next
  /// generation on.
  virtual void lockGene(std::size_t index, double value) = 0;
  virtual void unlockGene(std::size_t index) = 0;
  /// Locked genes, ascending index.
  virtual std::vector<LockedGene> lockedGenes() const = 0;

  /// New settings from the next generation on (the seed and the optimiser never change).
  /// Errors (and no change) if they are invalid.
  virtual Diagnostics updateSettings(const GaSettings& settings) = 0;
  virtual const GaSettings& settings() const = 0;

  /// Everything needed to continue the run later (the generation file's content).
  virtual GenerationSnapshot snapshot() const = 0;
};

/// The optimiser settings.optimiser names, for problem (which must outlive it) with
/// thread_count workers (0 = every core). Throws std::invalid_argument for invalid settings.
std::unique_ptr<Optimiser> makeOptimiser(const Problem& problem, const GaSettings& settings, int thread_count);

}  // namespace gac::ga
