#pragma once
// What the optimiser tests watch a run with: every generation's statistics and population.

#include <limits>
#include <vector>

#include "core/ga/generation_observer.hpp"

namespace gac::ga::test {

/// A good_solution_value no fitness reaches: the run goes to its generation limit.
constexpr double kNever = -std::numeric_limits<double>::infinity();

/// Records every generation's statistics and population.
class GenerationRecorder : public GenerationObserver {
 public:
  void onGeneration(const GenerationStats& stats, const Population& population) override {
    history.push_back(stats);
    populations.push_back(population);
  }
  std::vector<GenerationStats> history;
  std::vector<Population> populations;
};

}  // namespace gac::ga::test
