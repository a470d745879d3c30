#pragma once
// What a running evolution publishes after every generation for the editor and the CLI:
// immutable once published, shared by pointer, never touched by the runner again.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::evolution {

/// One individual of the current generation as the population table shows it.
struct PopulationRow {
  double fitness = 0.0;
  std::vector<double> terms;   // EvolutionSnapshot::term_names order
  std::vector<double> genome;  // every gene in [0,1] (the editor replays a clicked row)
};

/// Per-generation history of a run (from the generation the runner started at).
struct EvolutionHistory {
  std::vector<int> generation;
  std::vector<double> best_fitness;
  std::vector<double> mean_fitness;
  std::vector<double> mutation_probability;
  std::vector<double> sigma;                     // CMA-ES's step size (all 0 for the GA)
  std::vector<std::vector<double>> best_genome;  // the best individual's genes, per generation
};

struct EvolutionSnapshot {
  ga::GenerationStats stats;                     // of the latest generation
  std::vector<std::string> term_names;
  std::vector<double> best_genome;               // the run's best so far; every gene in [0,1]
  ga::FitnessResult best_result;
  std::optional<double> best_error_percent;      // its final error; none without a final target or a measure
  std::shared_ptr<const sim::Trajectory> best_trajectory;  // at playback rate; null without a recorder
  std::shared_ptr<const EvolutionHistory> history;
  std::vector<PopulationRow> population;         // best first (CMA-ES: its latest sample)
  std::vector<ga::LockedGene> locked_genes;
  GaSettings settings;                           // in effect for the next generation
};

}  // namespace gac::evolution
