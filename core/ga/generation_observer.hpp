#pragma once
// Feedback from a running genetic algorithm (thesis GAOutputInterface): per-generation
// statistics for the CLI progress bar, the editor's plots and the log.

#include <cstdint>

#include "core/ga/population.hpp"

namespace gac::ga {

struct GenerationStats {
  int generation = 0;                // 1 = first generation
  double best = 0;                   // lowest fitness (CMA-ES: of the run so far)
  double mean = 0;                   // mean fitness
  double worst = 0;                  // highest fitness
  double mutation_probability = 0;   // in effect for breeding the next generation from this one (CMA-ES: 0)
  double diversity = 0;              // see ga::diversity()
  std::uint64_t evaluations = 0;     // cumulative problem evaluations of the run
  double seconds = 0;                // cumulative wall-clock time of the run
  double sigma = 0;                  // CMA-ES: step size after this generation (gene units); GA: 0
  int restart = 0;                   // CMA-ES: the restart that made this generation (0 = first)
};

/// Told about every new generation, on the thread that drives the algorithm.
class GenerationObserver {
 public:
  virtual ~GenerationObserver() = default;
  /// Called once a generation is evaluated and sorted best first.
  virtual void onGeneration(const GenerationStats& stats, const Population& population) = 0;
};

}  // namespace gac::ga
