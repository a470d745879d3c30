#include "core/ga/generation_snapshot.hpp"

#include <algorithm>
#include <string>

#include "core/ga/settings_hash.hpp"
#include "core/util/hashing.hpp"

namespace gac::ga {

std::vector<LockedGene> lockedGeneList(const LockedGeneMap& locks) {
  std::vector<LockedGene> list;
  for (const auto& [index, value] : locks) list.push_back({index, value});
  return list;
}

LockedGeneMap lockedGeneMap(const std::vector<LockedGene>& locks) {
  LockedGeneMap map;
  for (const LockedGene& lock : locks) map[lock.index] = lock.value;
  return map;
}

GenerationSnapshot makeSnapshot(const Problem& problem, const GaSettings& settings, std::uint64_t seed,
                                const Population& population, std::uint64_t evaluations, double seconds,
                                const LockedGeneMap& locks) {
  GenerationSnapshot snapshot;
  snapshot.dimension = problem.dimension();
  snapshot.population = population;
  snapshot.seed = seed;
  snapshot.settings_hash = settingsHash(settings);
  snapshot.evaluations = evaluations;
  snapshot.seconds = seconds;
  snapshot.locked_genes = lockedGeneList(locks);
  snapshot.term_names = problem.termNames();
  return snapshot;
}

Diagnostics checkResumable(const GenerationSnapshot& snapshot, OptimiserKind optimiser, std::size_t dimension) {
  Diagnostics diagnostics;
  const bool cmaes = optimiser == OptimiserKind::Cmaes;
  if (snapshot.cmaes.has_value() != cmaes) {
    diagnostics.error({}, cmaes ? "the generation was made by the GA, not CMA-ES (evolution.optimiser must match the run)"
                                : "the generation was made by CMA-ES, not the GA (evolution.optimiser must match the run)");
    return diagnostics;
  }
  if (snapshot.dimension != dimension)
    diagnostics.error({}, "the generation has genomes of " + std::to_string(snapshot.dimension) +
                              " genes but the problem needs " + std::to_string(dimension));
  if (snapshot.population.individuals.empty()) diagnostics.error({}, "the generation holds no individual");
  if (snapshot.population.generation < 1)
    diagnostics.error({}, "the generation number must be at least 1, got " +
                              std::to_string(snapshot.population.generation));
  for (std::size_t i = 0; i < snapshot.population.individuals.size(); ++i) {
    const auto& genome = snapshot.population.individuals[i].genome;
    const bool genes_valid = std::all_of(genome.begin(), genome.end(), [](double g) { return g >= 0.0 && g <= 1.0; });
    if (genome.size() != dimension || !genes_valid) {
      diagnostics.error({}, "individual " + std::to_string(i) + " has a genome that is not " +
                                std::to_string(dimension) + " genes in [0,1]");
      break;
    }
  }
  for (const LockedGene& lock : snapshot.locked_genes)
    if (lock.index >= dimension || !(lock.value >= 0.0 && lock.value <= 1.0))
      diagnostics.error({}, "locked gene " + std::to_string(lock.index) + " is out of range");
  return diagnostics;
}

void warnOfOtherSettings(const GenerationSnapshot& snapshot, const GaSettings& settings, Diagnostics& diagnostics) {
  const std::uint64_t now = settingsHash(settings);
  if (snapshot.settings_hash != now)
    diagnostics.warning({}, "the generation was made with other settings (hash " + toHex(snapshot.settings_hash) +
                                ", now " + toHex(now) + "); continuing with the new ones");
}

}  // namespace gac::ga
