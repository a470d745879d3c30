#pragma once
// Everything needed to continue a run exactly where it stopped (the generation file's
// content). No engine state is needed: every random draw is derived from (seed,
// generation, individual, purpose). A CMA-ES run adds its search state.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/ga/cmaes_state.hpp"
#include "core/ga/population.hpp"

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

}  // namespace gac::ga
