#pragma once
// Why a run ended, for the editor's Run tab and `gac evolve`'s output: the user should see
// what "good" meant (a fitness threshold is scaled by the task's standardising values, a final
// error threshold by the distance the task asks for).

#include <optional>
#include <string>

#include "core/model/evolution_settings.hpp"

namespace gac::evolution {

enum class RunEndReason {
  GenerationLimit,  // number_of_generations reached
  GoodError,        // the best's final error at most good_solution_error_percent
  GoodFitness,      // the best fitness at most good_solution_value
  Converged,        // CMA-ES has nothing left to try (every restart spent)
  Stopped,          // the user (Stop, Ctrl-C, a time budget) ended it
};

struct RunEnding {
  RunEndReason reason = RunEndReason::GenerationLimit;
  int generation = 0;
  double best_fitness = 0.0;
  std::optional<double> final_error_percent;  // the best's; none when the task has no final target
  GaSettings settings;                        // in effect at the end (its thresholds)
};

/// Why a run whose optimiser reports `finished` (or that was asked to stop) ended, in the order
/// the checks matter: a good solution first, then the generation limit, then a stop request.
RunEndReason runEndReason(bool finished, bool stop_requested, int generation, double best_fitness,
                          const std::optional<double>& final_error_percent, const GaSettings& settings);

/// True when `final_error_percent` meets settings.good_solution_error_percent.
bool goodByError(const std::optional<double>& final_error_percent, const GaSettings& settings);

/// One sentence, e.g. "good solution at generation 12: final error 0.84 % <= 1 %" or
/// "reached its generation limit (50); best fitness 0.52, final error 52.1 %".
std::string describeRunEnding(const RunEnding& end);

}  // namespace gac::evolution
