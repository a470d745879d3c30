#pragma once
// What both optimisers keep of a run besides their population and search: the master seed,
// the evaluations and wall-clock seconds so far, and the locked genes. A generation file
// carries it (GenerationSnapshot), so a resumed run counts on where it stopped. Also what
// both do alike with it: a generation's statistics, the checks of a genome handed in.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

struct RunProgress {
  /// A run from master seed `seed`, started now.
  explicit RunProgress(std::uint64_t run_seed) : seed(run_seed) {}

  std::uint64_t seed;             // every random draw of the run derives from it
  std::uint64_t evaluations = 0;  // cumulative problem evaluations
  double seconds_before = 0;      // wall-clock seconds of the run before it was (re)started
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  LockedGeneMap locked_genes;

  /// A new run from now (no evaluations, no seconds yet).
  void restart();
  /// Goes on with the run `snapshot` holds from now: its seed, counters and locked genes.
  void resume(const GenerationSnapshot& snapshot);
  /// Cumulative wall-clock seconds of the run.
  double elapsedSeconds() const;
  /// Holds gene `index` at value, clamped into [0,1] (NaN as 0).
  void lockGene(std::size_t index, double value);
};

/// The statistics of `population` (sorted best first) in a run of `evaluations` so far, with
/// `best` as its best fitness (CMA-ES: the run's best); no mutation probability, seconds,
/// sigma or restart yet.
GenerationStats generationStats(const Population& population, double best, std::uint64_t evaluations);

/// Errors for a genome injected into `population` of a problem of `dimension` genes: another
/// length, or no population yet.
Diagnostics checkInjectedGenome(std::span<const double> genome, std::size_t dimension, const Population& population);

/// A gene handed in from outside (an injected genome, a locked value): clamped into [0,1],
/// NaN as 0.
double clampedGene(double gene);

}  // namespace gac::ga
