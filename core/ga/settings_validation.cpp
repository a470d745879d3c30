#include "core/ga/settings_validation.hpp"

#include <cmath>
#include <string>

namespace gac::ga {

namespace {

struct Checker {
  const SourceRef& where;
  Diagnostics diagnostics;

  void require(bool condition, const char* attribute, const std::string& message) {
    if (condition) return;
    SourceRef at = where;
    at.element = at.element.empty() ? std::string("GA_settings/") + attribute
                                    : at.element + "/" + attribute;
    diagnostics.error(at, message);
  }
  void fraction(double value, const char* attribute) {
    require(std::isfinite(value) && value >= 0.0 && value <= 1.0, attribute,
            "must be between 0 and 1, got " + std::to_string(value));
  }
};

}  // namespace

Diagnostics validateGaSettings(const GaSettings& s, const SourceRef& where) {
  Checker check{where, {}};
  check.require(s.number_of_individuals >= 2, "number_of_individuals",
                "must be at least 2, got " + std::to_string(s.number_of_individuals));
  check.require(s.number_of_generations >= 1, "number_of_generations",
                "must be at least 1, got " + std::to_string(s.number_of_generations));
  check.fraction(s.selection_rate, "selection_rate");
  check.fraction(s.discard_rate, "discard_rate");
  check.require(!(s.selection_rate + s.discard_rate > 1.0), "discard_rate",
                "selection_rate + discard_rate must not exceed 1");
  check.fraction(s.mutation_probability, "mutation_probability");
  check.fraction(s.min_mutation_probability, "min_mutation_probability");
  check.fraction(s.max_mutation_probability, "max_mutation_probability");
  check.require(!(s.min_mutation_probability > s.max_mutation_probability),
                "min_mutation_probability", "must not exceed max_mutation_probability");
  check.require(std::isfinite(s.mutation_probability_normalizer) &&
                    s.mutation_probability_normalizer > 0.0,
                "mutation_probability_normalizer",
                "must be a positive number, got " + std::to_string(s.mutation_probability_normalizer));
  check.require(!std::isnan(s.good_solution_value), "a_good_solution_value", "must be a number");
  check.require(!s.good_solution_error_percent ||
                    (std::isfinite(*s.good_solution_error_percent) && *s.good_solution_error_percent >= 0.0),
                "good_solution_error_percent", "must be a non-negative number");
  check.require(std::isfinite(s.first_generation_factor) && s.first_generation_factor >= 1.0,
                "first_generation_factor",
                "must be at least 1, got " + std::to_string(s.first_generation_factor));
  check.fraction(s.mutation_range, "mutation_range");
  check.require(std::isfinite(s.elite_similarity_threshold) && s.elite_similarity_threshold >= 0.0,
                "elite_similarity_threshold", "must be a non-negative number");
  check.require(s.threads >= 0, "threads", "must be 0 (every core) or more");
  // CMA-ES (the Optimiser extension element of Application_inputs.xml).
  auto cmaes = [&](bool condition, const char* attribute, const std::string& message) {
    if (condition) return;
    SourceRef at = where;
    at.element = at.element.empty() ? std::string("Optimiser/") + attribute : at.element + "/" + attribute;
    check.diagnostics.error(at, message);
  };
  cmaes(s.cmaes.population == 0 || s.cmaes.population >= 2, "population",
        "must be 0 (4 + floor(3 ln n)) or at least 2, got " + std::to_string(s.cmaes.population));
  cmaes(std::isfinite(s.cmaes.initial_step_size) && s.cmaes.initial_step_size > 0.0 &&
            s.cmaes.initial_step_size <= 1.0,
        "initial_step_size", "must be in (0, 1] (gene units), got " + std::to_string(s.cmaes.initial_step_size));
  cmaes(s.cmaes.max_restarts >= 0 && s.cmaes.max_restarts <= kMaxCmaesRestarts, "max_restarts",
        "must be between 0 and " + std::to_string(kMaxCmaesRestarts) + ", got " + std::to_string(s.cmaes.max_restarts));
  return std::move(check.diagnostics);
}

}  // namespace gac::ga
