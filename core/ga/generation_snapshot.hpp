#pragma once
// Everything needed to continue a run exactly where it stopped (the generation file's
// content). No engine state is needed: every random draw is derived from (seed,
// generation, individual, purpose). A CMA-ES run adds its search state.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/ga/cmaes_state.hpp"
#include "core/ga/population.hpp"
#include "core/ga/problem.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

struct LockedGene {
  std::size_t index = 0;
  double value = 0;  // in [0,1]
  friend bool operator==(const LockedGene&, const LockedGene&) = default;
};

struct GenerationSnapshot {
  std::size_t dimension = 0;             // genes per genome
  Population population;                 // sorted best first
  std::uint64_t seed = 0;                // master seed of the run
  std::uint64_t settings_hash = 0;       // ga::settingsHash of the settings that made it
  std::uint64_t evaluations = 0;         // cumulative evaluations so far
  double seconds = 0;                    // cumulative wall-clock seconds so far
  std::vector<LockedGene> locked_genes;  // ascending index
  std::vector<std::string> term_names;   // names of FitnessResult::terms
  std::optional<CmaesState> cmaes;       // set for a CMA-ES run (population = its latest sample)
  friend bool operator==(const GenerationSnapshot&, const GenerationSnapshot&) = default;
};

/// Locked genes by index (how the optimisers hold them) and as the snapshot's ascending list.
using LockedGeneMap = std::map<std::size_t, double>;
std::vector<LockedGene> lockedGeneList(const LockedGeneMap& locks);
LockedGeneMap lockedGeneMap(const std::vector<LockedGene>& locks);

/// The snapshot of a run at `population`, made with `settings` from master seed `seed`;
/// the caller adds what only it has (CMA-ES' search state).
GenerationSnapshot makeSnapshot(const Problem& problem, const GaSettings& settings, std::uint64_t seed,
                                const Population& population, std::uint64_t evaluations, double seconds,
                                const LockedGeneMap& locks);

/// Errors for a snapshot that `optimiser` cannot resume from with a problem of `dimension`
/// genes: the other optimiser's, other dimensions, no individual, a generation below 1,
/// genomes outside [0,1], locked genes out of range.
Diagnostics checkResumable(const GenerationSnapshot& snapshot, OptimiserKind optimiser, std::size_t dimension);

/// A warning in `diagnostics` when the snapshot was made with other settings than
/// `settings` (the run goes on with the new ones).
void warnOfOtherSettings(const GenerationSnapshot& snapshot, const GaSettings& settings, Diagnostics& diagnostics);

}  // namespace gac::ga
