#pragma once
// `gac evolve`'s progress report, one update per generation: a bar redrawn in place on a
// terminal, one plain line per generation otherwise, nothing when quiet.

#include <cstdint>
#include <cstdio>
#include <optional>

#include "core/ga/generation_observer.hpp"

namespace gac::cli {

enum class ProgressStyle { Bar, Lines, Quiet };

/// Bar when `stream` is a terminal, else lines; Quiet when `quiet`.
ProgressStyle chooseProgressStyle(std::FILE* stream, bool quiet);

class EvolveProgress : public ga::GenerationObserver {
 public:
  /// Reports to `stream`; `total_generations` is the run's last generation; `start` is
  /// where this session began (zeros for a new run, the generation file's for a resumed one);
  /// `budget_seconds` is this session's wall-clock budget, when it has one: the run then ends
  /// at whichever comes first, so the ETA and the bar count toward that.
  EvolveProgress(ProgressStyle style, int total_generations, std::FILE* stream, ga::GenerationStats start = {},
                 std::optional<double> budget_seconds = std::nullopt);
  void onGeneration(const ga::GenerationStats& stats, const ga::Population& population) override;
  /// Ends the bar's line (call once the run is over).
  void finish();

 private:
  ProgressStyle style_;
  int total_generations_;
  std::FILE* stream_;
  ga::GenerationStats start_;  // rates and ETA count from here
  std::optional<double> budget_seconds_;
  bool bar_drawn_ = false;
};

}  // namespace gac::cli
