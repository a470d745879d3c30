#include "core/model/settings_validation.hpp"

#include <cmath>

#include "core/util/json_pointer.hpp"
#include "core/util/number_format.hpp"

namespace gac {

namespace {

class SettingsChecker {
 public:
  std::vector<SettingProblem> problems;

  void fail(const std::string& path, std::string message) { problems.push_back({path, std::move(message)}); }

  bool finite(double value, const std::string& path, const std::string& what) {
    if (std::isfinite(value)) return true;
    fail(path, what + " must be a finite number, got " + formatNumber(value));
    return false;
  }
  void probability(double value, const std::string& path, const std::string& what) {
    if (finite(value, path, what) && (value < 0.0 || value > 1.0))
      fail(path, what + " must be a probability in [0, 1], got " + formatNumber(value));
  }
  void atLeast(long long value, long long minimum, const std::string& path, const std::string& what) {
    if (value < minimum)
      fail(path, what + " must be at least " + std::to_string(minimum) + ", got " + std::to_string(value));
  }
  void range(const GeneRange& range, const std::string& path, const std::string& what) {
    if (finite(range.min, path + "/min", what + " min") && finite(range.max, path + "/max", what + " max") &&
        range.min > range.max)
      fail(path + "/min", what + " min " + formatNumber(range.min) + " is above max " + formatNumber(range.max));
  }
  void sinusoidRanges(const SinusoidRanges& ranges, const std::string& path, const std::string& what) {
    range(ranges.amplitude_deg, path + "/amplitude_deg", what + ": amplitude");
    range(ranges.frequency_rad_per_s, path + "/frequency_rad_per_s", what + ": frequency");
    range(ranges.phase_deg, path + "/phase_deg", what + ": phase");
  }
};

void checkGa(const GaSettings& ga, SettingsChecker& check) {
  const std::string base = "/evolution/ga/";
  if (ga.genotype_dimension < 0)
    check.atLeast(ga.genotype_dimension, 0, base + "genotype_dimension", "genotype dimension");
  check.atLeast(ga.number_of_individuals, 2, base + "number_of_individuals", "population size (number_of_individuals)");
  check.atLeast(ga.number_of_generations, 1, base + "number_of_generations", "number_of_generations");
  check.probability(ga.selection_rate, base + "selection_rate", "selection_rate");
  check.probability(ga.discard_rate, base + "discard_rate", "discard_rate");
  if (ga.selection_rate + ga.discard_rate > 1.0)
    check.fail(base + "discard_rate", "selection_rate + discard_rate must not exceed 1, got " +
                                          formatNumber(ga.selection_rate + ga.discard_rate));
  check.probability(ga.mutation_probability, base + "mutation_probability", "mutation_probability");
  check.probability(ga.min_mutation_probability, base + "min_mutation_probability", "min_mutation_probability");
  check.probability(ga.max_mutation_probability, base + "max_mutation_probability", "max_mutation_probability");
  if (ga.min_mutation_probability > ga.max_mutation_probability)
    check.fail(base + "min_mutation_probability",
               "min_mutation_probability " + formatNumber(ga.min_mutation_probability) +
                   " is above max_mutation_probability " + formatNumber(ga.max_mutation_probability));
  if (check.finite(ga.mutation_probability_normalizer, base + "mutation_probability_normalizer",
                   "mutation_probability_normalizer") &&
      ga.mutation_probability_normalizer <= 0.0)
    check.fail(base + "mutation_probability_normalizer", "mutation_probability_normalizer must be positive, got " +
                                                             formatNumber(ga.mutation_probability_normalizer));
  // Infinity is a stopping value too: -inf never stops early (`gac bench-ga` uses it).
  if (std::isnan(ga.good_solution_value))
    check.fail(base + "good_solution_value", "a_good_solution_value must be a number");
  if (ga.good_solution_error_percent &&
      check.finite(*ga.good_solution_error_percent, base + "good_solution_error_percent",
                   "good_solution_error_percent") &&
      *ga.good_solution_error_percent < 0.0)
    check.fail(base + "good_solution_error_percent", "good_solution_error_percent must not be negative, got " +
                                                         formatNumber(*ga.good_solution_error_percent));
  if (ga.load_generation && ga.generation_file.empty())
    check.fail(base + "generation_file", "load_generation is on but no generation file is named");
  check.atLeast(ga.threads, 0, base + "threads", "threads (0: every core)");
  if (check.finite(ga.first_generation_factor, base + "first_generation_factor", "first_generation_factor") &&
      ga.first_generation_factor < 1.0)
    check.fail(base + "first_generation_factor",
               "first_generation_factor must be at least 1, got " + formatNumber(ga.first_generation_factor));
  if (check.finite(ga.mutation_range, base + "mutation_range", "mutation_range") &&
      (ga.mutation_range <= 0.0 || ga.mutation_range > 1.0))
    check.fail(base + "mutation_range", "mutation_range must lie in (0, 1], got " + formatNumber(ga.mutation_range));
  if (check.finite(ga.elite_similarity_threshold, base + "elite_similarity_threshold", "elite_similarity_threshold") &&
      ga.elite_similarity_threshold < 0.0)
    check.fail(base + "elite_similarity_threshold",
               "elite_similarity_threshold must not be negative, got " + formatNumber(ga.elite_similarity_threshold));
  check.sinusoidRanges(ga.gene_ranges, base + "gene_ranges", "gene ranges");
  for (const auto& [joint, ranges] : ga.joint_gene_ranges)
    check.sinusoidRanges(ranges, base + "joint_gene_ranges/" + jsonPointerToken(joint),
                         "gene ranges of joint \"" + joint + "\"");
}

// CMA-ES's settings live beside the GA's in files: /evolution/optimiser, /evolution/cmaes.
void checkCmaes(const CmaesSettings& cmaes, SettingsChecker& check) {
  const std::string base = "/evolution/cmaes/";
  if (cmaes.population != 0 && cmaes.population < 2)
    check.fail(base + "population", "CMA-ES population must be 0 (4 + floor(3 ln n)) or at least 2, got " +
                                        std::to_string(cmaes.population));
  if (check.finite(cmaes.initial_step_size, base + "initial_step_size", "CMA-ES initial_step_size") &&
      (cmaes.initial_step_size <= 0.0 || cmaes.initial_step_size > 1.0))
    check.fail(base + "initial_step_size", "CMA-ES initial_step_size must lie in (0, 1] (gene units), got " +
                                               formatNumber(cmaes.initial_step_size));
  if (cmaes.max_restarts < 0 || cmaes.max_restarts > kMaxCmaesRestarts)
    check.fail(base + "max_restarts", "CMA-ES max_restarts must be between 0 and " + std::to_string(kMaxCmaesRestarts) +
                                          ", got " + std::to_string(cmaes.max_restarts));
}

}  // namespace

std::vector<SettingProblem> gaSettingsProblems(const GaSettings& settings) {
  SettingsChecker check;
  checkGa(settings, check);
  checkCmaes(settings.cmaes, check);
  return std::move(check.problems);
}

Diagnostics validateGaSettings(const GaSettings& settings, const SourceRef& where) {
  Diagnostics diagnostics;
  for (SettingProblem& problem : gaSettingsProblems(settings))
    diagnostics.error(SourceRef{where.file, where.line, problem.path}, std::move(problem.message));
  return diagnostics;
}

}  // namespace gac
