#include "core/evolution/run_ending.hpp"

#include <cstdio>

namespace gac::evolution {

namespace {

std::string number(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string errorText(const std::optional<double>& percent) {
  return percent ? "final error " + number("%.3g", *percent) + " %" : std::string("no final target to measure an error on");
}

}  // namespace

bool goodByError(const std::optional<double>& final_error_percent, const GaSettings& settings) {
  return final_error_percent && settings.good_solution_error_percent &&
         *final_error_percent <= *settings.good_solution_error_percent;
}

RunEndReason runEndReason(bool finished, bool stop_requested, int generation, double best_fitness,
                          const std::optional<double>& final_error_percent, const GaSettings& settings) {
  if (goodByError(final_error_percent, settings)) return RunEndReason::GoodError;
  if (finished && best_fitness <= settings.good_solution_value) return RunEndReason::GoodFitness;
  if (generation >= settings.number_of_generations) return RunEndReason::GenerationLimit;
  if (stop_requested || !finished) return RunEndReason::Stopped;
  return RunEndReason::Converged;
}

std::string describeRunEnding(const RunEnding& end) {
  const std::string at = " at generation " + std::to_string(end.generation);
  const std::string best = "best fitness " + number("%.5g", end.best_fitness) + ", " + errorText(end.final_error_percent);
  switch (end.reason) {
    case RunEndReason::GoodError:
      return "good solution" + at + ": " + errorText(end.final_error_percent) + " <= " +
             number("%.3g", end.settings.good_solution_error_percent.value_or(0.0)) + " % (best fitness " +
             number("%.5g", end.best_fitness) + ")";
    case RunEndReason::GoodFitness:
      return "good solution" + at + ": best fitness " + number("%.5g", end.best_fitness) + " <= " +
             number("%.5g", end.settings.good_solution_value) + " (the good solution value), " +
             errorText(end.final_error_percent);
    case RunEndReason::GenerationLimit:
      return "reached its generation limit (" + std::to_string(end.settings.number_of_generations) + "); " + best;
    case RunEndReason::Converged:
      return "CMA-ES converged" + at + " with every restart spent; " + best;
    case RunEndReason::Stopped:
      return "stopped" + at + " before its generation limit (" + std::to_string(end.settings.number_of_generations) +
             "); " + best;
  }
  return {};
}

}  // namespace gac::evolution
