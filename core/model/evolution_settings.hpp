#pragma once
// How the application runs and how the genetic algorithm searches (thesis appendix A.3,
// Application_inputs.xml, and beyond: seed, threads, operator choices, gene ranges).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/model/vec3.hpp"

namespace gac {

enum class SelectionMethod { Roulette, Category };
enum class CrossoverMethod { Linear, Blend, FitnessProportioned };
enum class MutationMode { Static, Dynamic };
/// Which search runs: the thesis' genetic algorithm or CMA-ES (docs/genetic-algorithm.md).
enum class OptimiserKind { Ga, Cmaes };

/// A closed interval a gene in [0,1] maps onto linearly.
struct GeneRange {
  double min = 0.0;
  double max = 1.0;
  friend bool operator==(const GeneRange&, const GeneRange&) = default;
};

/// The real-unit ranges of one joint's sinusoid theta = a sin(w t + p).
struct SinusoidRanges {
  GeneRange amplitude_deg{0.0, 45.0};
  GeneRange frequency_rad_per_s{0.0, 10.0};
  GeneRange phase_deg{0.0, 360.0};
  friend bool operator==(const SinusoidRanges&, const SinusoidRanges&) = default;
};

/// Most IPOP restarts allowed: each doubles the population (2^20 lambda is plenty).
inline constexpr int kMaxCmaesRestarts = 20;

/// CMA-ES (Hansen's tutorial 2016) with IPOP restarts (Auger & Hansen 2005). Files keep these
/// at evolution.cmaes, beside evolution.ga.
struct CmaesSettings {
  int population = 0;             // lambda, samples per generation; 0 = 4 + floor(3 ln n)
  double initial_step_size = 0.3; // sigma0, in gene units (genes are in [0,1])
  bool restarts = true;           // restart with twice the population when the search stalls
  int max_restarts = 9;
  friend bool operator==(const CmaesSettings&, const CmaesSettings&) = default;
};

// The search settings of a run. number_of_generations, good_solution_value, seed, threads and
// the gene ranges hold for both optimisers; `optimiser` (evolution.optimiser in files) picks
// one, and the GA fields are the GA's, `cmaes` CMA-ES's.
/// New documents stop at this final error (the thesis' success criterion, 1 % of the distance).
inline constexpr double kDefaultGoodSolutionErrorPercent = 1.0;

struct GaSettings {
  int genotype_dimension = 0;                // 0 = derive from the task; else must equal it
  int number_of_individuals = 100;
  int number_of_generations = 50;
  double selection_rate = 0.1;               // fraction of best individuals copied (elitism)
  double discard_rate = 0.1;                 // fraction of worst replaced by random individuals
  double mutation_probability = 0.3;         // static mode
  double min_mutation_probability = 0.0;     // dynamic mode
  double max_mutation_probability = 0.4;
  double mutation_probability_normalizer = 4.0;  // RF in eq. 3.7
  MutationMode mutation_mode = MutationMode::Dynamic;  // use_dynamic_mutation_probability
  double good_solution_value = 0.05;         // stop when best <= this (a fitness: scaled by the standardising values)
  // Stop when the best individual's final error (final_error_percent: of the distance the task
  // asks for) is at most this; none: not used (thesis files state only good_solution_value).
  std::optional<double> good_solution_error_percent;
  bool load_generation = false;
  std::string generation_file = "Last_generation_file.dna";

  std::uint64_t seed = 1;
  int threads = 0;                           // 0 = every core
  double first_generation_factor = 2.0;      // first random generation is this much larger
  SelectionMethod selection = SelectionMethod::Category;
  CrossoverMethod crossover = CrossoverMethod::Linear;
  double mutation_range = 0.1;               // a mutated gene moves by U[-range, range]
  double elite_similarity_threshold = 0.01;  // category selection: closer elite members leave the elite
  SinusoidRanges gene_ranges;                // for every joint unless overridden
  std::map<std::string, SinusoidRanges> joint_gene_ranges;  // joint name -> override
  OptimiserKind optimiser = OptimiserKind::Ga;
  CmaesSettings cmaes;
  friend bool operator==(const GaSettings&, const GaSettings&) = default;
};

struct CameraSettings {
  Vec3 position{-435.0, 8.0, 25.0};
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 45.0;
  friend bool operator==(const CameraSettings&, const CameraSettings&) = default;
};

struct EvolutionSettings {
  bool show_rendering = false;
  bool structure_debug = false;
  bool load_environment = false;
  std::string load_environment_file = "SDK_Physics_environment.cdb";
  bool save_environment_at_last_frame = true;
  std::string save_environment_file = "New_SDK_Physics_environment.cdb";
  CameraSettings camera;
  Vec3 structure_position;                   // Structure_settings: offset applied to the character
  std::string scene_model_name;
  GaSettings ga;
  // The animation kept with the document (the editor's "Use shown individual"): every gene
  // in [0,1], Task::genomeLength() of them; empty when none is kept. Not in the thesis XML.
  std::vector<double> animation_genome;
  friend bool operator==(const EvolutionSettings&, const EvolutionSettings&) = default;
};

}  // namespace gac
