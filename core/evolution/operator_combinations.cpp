#include "core/evolution/operator_combinations.hpp"

#include "core/model/enum_names.hpp"

namespace gac::evolution {

std::string OperatorCombination::name() const {
  return std::string(toString(selection)) + "-" + std::string(toString(crossover)) + "-" +
         std::string(toString(mutation));
}

GaSettings OperatorCombination::appliedTo(GaSettings settings) const {
  settings.selection = selection;
  settings.crossover = crossover;
  settings.mutation_mode = mutation;
  return settings;
}

std::vector<OperatorCombination> allOperatorCombinations() {
  std::vector<OperatorCombination> combinations;
  for (SelectionMethod selection : {SelectionMethod::Roulette, SelectionMethod::Category})
    for (CrossoverMethod crossover :
         {CrossoverMethod::Linear, CrossoverMethod::Blend, CrossoverMethod::FitnessProportioned})
      for (MutationMode mutation : {MutationMode::Static, MutationMode::Dynamic})
        combinations.push_back({selection, crossover, mutation});
  return combinations;
}

}  // namespace gac::evolution
