#pragma once
// The thesis' operator study (section 5.2): every selection x crossover x mutation combination.

#include <string>
#include <vector>

#include "core/model/evolution_settings.hpp"

namespace gac::evolution {

struct OperatorCombination {
  SelectionMethod selection = SelectionMethod::Category;
  CrossoverMethod crossover = CrossoverMethod::Linear;
  MutationMode mutation = MutationMode::Dynamic;

  /// "SELECTION-CROSSOVER-MUTATION" in the project files' names: "category-fitness-proportioned-dynamic".
  std::string name() const;
  /// `settings` with these operators.
  GaSettings appliedTo(GaSettings settings) const;
};

/// The 12 combinations: roulette before category, then linear, blend, fitness-proportioned,
/// then static before dynamic.
std::vector<OperatorCombination> allOperatorCombinations();

}  // namespace gac::evolution
