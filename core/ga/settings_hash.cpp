#include "core/ga/settings_hash.hpp"

#include <string_view>

#include "core/util/hashing.hpp"

namespace gac::ga {

namespace {

void addRange(Fnv1a64& hash, const GeneRange& range) {
  hash.add(range.min);
  hash.add(range.max);
}

void addSinusoidRanges(Fnv1a64& hash, const SinusoidRanges& ranges) {
  addRange(hash, ranges.amplitude_deg);
  addRange(hash, ranges.frequency_rad_per_s);
  addRange(hash, ranges.phase_deg);
}

}  // namespace

std::uint64_t settingsHash(const GaSettings& s) {
  Fnv1a64 hash;
  hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.genotype_dimension)));
  hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.number_of_individuals)));
  hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.number_of_generations)));
  hash.add(s.selection_rate);
  hash.add(s.discard_rate);
  hash.add(s.mutation_probability);
  hash.add(s.min_mutation_probability);
  hash.add(s.max_mutation_probability);
  hash.add(s.mutation_probability_normalizer);
  hash.add(static_cast<std::uint64_t>(s.mutation_mode));
  hash.add(s.good_solution_value);
  if (s.good_solution_error_percent) hash.add(*s.good_solution_error_percent);  // absent: the hash of older files
  hash.add(s.seed);
  hash.add(s.first_generation_factor);
  hash.add(static_cast<std::uint64_t>(s.selection));
  hash.add(static_cast<std::uint64_t>(s.crossover));
  hash.add(s.mutation_range);
  hash.add(s.elite_similarity_threshold);
  addSinusoidRanges(hash, s.gene_ranges);
  hash.add(static_cast<std::uint64_t>(s.joint_gene_ranges.size()));
  for (const auto& [joint, ranges] : s.joint_gene_ranges) {
    hash.add(joint);
    addSinusoidRanges(hash, ranges);
  }
  // Only a CMA-ES run hashes its settings, so a GA run's hash is what it always was.
  if (s.optimiser == OptimiserKind::Cmaes) {
    hash.add(std::string_view("cmaes"));
    hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.cmaes.population)));
    hash.add(s.cmaes.initial_step_size);
    hash.add(static_cast<std::uint64_t>(s.cmaes.restarts));
    hash.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.cmaes.max_restarts)));
  }
  return hash.value();
}

}  // namespace gac::ga
