// `gac bench-ga`: the genetic algorithm or CMA-ES (--optimiser) on analytic problems (sphere,
// Rastrigin, ellipsoid, Rosenbrock), to test and compare them without physics. `--study`
// reproduces the thesis' section 5.2 comparison: every selection x crossover x mutation
// combination of the GA over several seeds.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli/command.hpp"
#include "core/ga/analytic_problems.hpp"
#include "core/io/csv_log.hpp"
#include "core/ga/genetic_algorithm.hpp"
#include "core/ga/optimiser.hpp"
#include "core/util/hashing.hpp"
#include "core/model/settings_validation.hpp"
#include "core/io/generation_file.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/number_format.hpp"

namespace gac::cli {

namespace {

struct BenchGaOptions {
  std::string problem = "sphere";
  std::string optimiser = "ga";
  int dimension = 10;
  bool population_given = false;  // --population: the GA's individuals or CMA-ES's lambda
  std::optional<std::string> selection;
  std::optional<std::string> crossover;
  std::optional<std::string> mutation;
  GaSettings settings;
  int threads = 1;
  bool json = false;
  bool study = false;
  int study_seeds = 5;
  double threshold = 0.05;
  std::string log_path;
  std::string generation_path;
  std::string resume_path;
  int stop_after = 0;
};

const std::map<std::string, SelectionMethod> kSelections{{"roulette", SelectionMethod::Roulette},
                                                         {"category", SelectionMethod::Category}};
const std::map<std::string, CrossoverMethod> kCrossovers{
    {"linear", CrossoverMethod::Linear},
    {"blend", CrossoverMethod::Blend},
    {"fitness-proportioned", CrossoverMethod::FitnessProportioned}};
const std::map<std::string, MutationMode> kMutations{{"static", MutationMode::Static},
                                                     {"dynamic", MutationMode::Dynamic}};

template <typename Enum>
std::string nameOf(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, candidate] : names)
    if (candidate == value) return name;
  return "?";
}

/// JSON number text for value, exact and shortest (JSON has no infinity or NaN: null).
std::string jsonNumber(double value) { return std::isfinite(value) ? formatNumber(value) : "null"; }

/// Records when the best fitness first reaches a threshold.
class ThresholdWatch : public ga::GenerationObserver {
 public:
  explicit ThresholdWatch(double threshold) : threshold_(threshold) {}
  void onGeneration(const ga::GenerationStats& stats, const ga::Population&) override {
    if (!evaluations_to_threshold && stats.best <= threshold_)
      evaluations_to_threshold = stats.evaluations;
  }
  std::optional<std::uint64_t> evaluations_to_threshold;

 private:
  double threshold_;
};

/// Requests a stop once a generation number is reached (simulates an interrupted run).
class StopAfter : public ga::GenerationObserver {
 public:
  StopAfter(ga::Optimiser& algorithm, int generation)
      : algorithm_(algorithm), generation_(generation) {}
  void onGeneration(const ga::GenerationStats& stats, const ga::Population&) override {
    if (generation_ > 0 && stats.generation >= generation_) algorithm_.requestStop();
  }

 private:
  ga::Optimiser& algorithm_;
  int generation_;
};

std::unique_ptr<ga::Problem> makeProblem(const BenchGaOptions& options) {
  return std::make_unique<ga::AnalyticProblem>(ga::analyticFunction(options.problem),
                                               static_cast<std::size_t>(options.dimension));
}

int runSingle(const BenchGaOptions& options, GaSettings settings) {
  if (options.selection) settings.selection = kSelections.at(*options.selection);
  if (options.crossover) settings.crossover = kCrossovers.at(*options.crossover);
  if (options.mutation) settings.mutation_mode = kMutations.at(*options.mutation);
  const auto problem = makeProblem(options);
  const std::unique_ptr<ga::Optimiser> optimiser = ga::makeOptimiser(*problem, settings, options.threads);
  ga::Optimiser& algorithm = *optimiser;

  std::optional<io::CsvLogObserver> log;
  if (!options.log_path.empty()) {
    log.emplace(options.log_path, settings.optimiser);
    if (log->diagnostics().hasErrors()) {
      std::cerr << log->diagnostics().toString();
      return 1;
    }
    algorithm.addObserver(*log);
  }
  std::optional<io::GenerationFileObserver> generation_file;
  if (!options.generation_path.empty()) {
    generation_file.emplace(options.generation_path, algorithm);
    algorithm.addObserver(*generation_file);
  }
  StopAfter stop_after(algorithm, options.stop_after);
  algorithm.addObserver(stop_after);

  if (!options.resume_path.empty()) {
    const Diagnostics loaded = io::loadGenerationFile(algorithm, options.resume_path);
    std::cerr << loaded.toString();
    if (loaded.hasErrors()) return 1;
  }
  algorithm.run();

  if (generation_file && generation_file->diagnostics().hasErrors()) {
    std::cerr << generation_file->diagnostics().toString();
    return 1;
  }
  const ga::Population& population = algorithm.population();
  const ga::Individual& best = algorithm.best();
  const bool cmaes = settings.optimiser == OptimiserKind::Cmaes;
  if (options.json) {
    std::ostringstream genome;
    for (std::size_t i = 0; i < best.genome.size(); ++i)
      genome << (i ? ", " : "") << formatNumber(best.genome[i]);
    std::cout << "{\"problem\": \"" << options.problem << "\", \"dimension\": " << options.dimension
              << ", \"optimiser\": \"" << toString(settings.optimiser) << "\""
              << ", \"generation\": " << population.generation
              << ", \"best_fitness\": " << jsonNumber(best.result.fitness)
              << ", \"evaluations\": " << algorithm.stats().evaluations
              << ", \"seconds\": " << jsonNumber(algorithm.stats().seconds);
    if (cmaes)
      std::cout << ", \"sigma\": " << jsonNumber(algorithm.stats().sigma)
                << ", \"restarts\": " << algorithm.snapshot().cmaes->restart
                << ", \"population\": " << population.individuals.size();
    std::cout << ", \"best_genome\": [" << genome.str() << "]"
              << ", \"population_hash\": \"" << toHex(ga::populationHash(population)) << "\"}\n";
  } else if (cmaes) {
    std::cout << options.problem << "-" << options.dimension << " (cmaes): best "
              << formatNumber(best.result.fitness) << " at generation " << population.generation << ", "
              << algorithm.stats().evaluations << " evaluations, sigma " << formatNumber(algorithm.stats().sigma)
              << ", " << algorithm.snapshot().cmaes->restart << " restarts, " << algorithm.stats().seconds
              << " s, population hash " << toHex(ga::populationHash(population)) << "\n";
  } else {
    std::cout << options.problem << "-" << options.dimension << " ("
              << nameOf(kSelections, settings.selection) << ", "
              << nameOf(kCrossovers, settings.crossover) << ", "
              << nameOf(kMutations, settings.mutation_mode) << "): best "
              << formatNumber(best.result.fitness) << " at generation " << population.generation
              << ", " << algorithm.stats().evaluations << " evaluations, "
              << algorithm.stats().seconds << " s, population hash "
              << toHex(ga::populationHash(population)) << "\n";
  }
  return 0;
}

int runStudy(const BenchGaOptions& options, const GaSettings& base) {
  const auto problem = makeProblem(options);
  std::ostringstream json_rows;
  if (!options.json)
    std::printf("%-9s %-21s %-8s %14s %8s %18s\n", "selection", "crossover", "mutation",
                "mean best", "solved", "mean evals to thr");
  bool first_row = true;
  for (const auto& [selection_name, selection] : kSelections)
    for (const auto& [crossover_name, crossover] : kCrossovers)
      for (const auto& [mutation_name, mutation] : kMutations) {
        double best_sum = 0;
        int solved = 0;
        double evaluations_sum = 0;
        for (int k = 0; k < options.study_seeds; ++k) {
          GaSettings settings = base;
          settings.selection = selection;
          settings.crossover = crossover;
          settings.mutation_mode = mutation;
          settings.seed = base.seed + static_cast<std::uint64_t>(k);
          ga::GeneticAlgorithm algorithm(*problem, settings, options.threads);
          ThresholdWatch watch(options.threshold);
          algorithm.addObserver(watch);
          algorithm.run();
          best_sum += algorithm.population().best().result.fitness;
          if (watch.evaluations_to_threshold) {
            ++solved;
            evaluations_sum += static_cast<double>(*watch.evaluations_to_threshold);
          }
        }
        const double mean_best = best_sum / options.study_seeds;
        const double mean_evaluations =
            solved ? evaluations_sum / solved : std::numeric_limits<double>::quiet_NaN();
        if (options.json) {
          json_rows << (first_row ? "\n  " : ",\n  ") << "{\"selection\": \"" << selection_name
                    << "\", \"crossover\": \"" << crossover_name << "\", \"mutation\": \""
                    << mutation_name << "\", \"mean_best\": " << jsonNumber(mean_best)
                    << ", \"solved\": " << solved << ", \"runs\": " << options.study_seeds
                    << ", \"mean_evaluations_to_threshold\": " << jsonNumber(mean_evaluations)
                    << "}";
        } else {
          std::printf("%-9s %-21s %-8s %14.6g %5d/%-2d %18.0f\n", selection_name.c_str(),
                      crossover_name.c_str(), mutation_name.c_str(), mean_best, solved,
                      options.study_seeds, mean_evaluations);
        }
        first_row = false;
      }
  if (options.json)
    std::cout << "{\"problem\": \"" << options.problem << "\", \"dimension\": " << options.dimension
              << ", \"threshold\": " << jsonNumber(options.threshold) << ", \"rows\": ["
              << json_rows.str() << "\n]}\n";
  else
    std::printf("(%s-%d, %d individuals, %d generations, %d seeds from %llu; threshold %g)\n",
                options.problem.c_str(), options.dimension, base.number_of_individuals,
                base.number_of_generations, options.study_seeds,
                static_cast<unsigned long long>(base.seed), options.threshold);
  return 0;
}

int runBenchGa(const BenchGaOptions& options) {
  GaSettings settings = options.settings;
  settings.optimiser = *parseOptimiserKind(options.optimiser);
  if (settings.optimiser == OptimiserKind::Cmaes && options.population_given)
    settings.cmaes.population = settings.number_of_individuals;
  Diagnostics problems = validateGaSettings(settings, {"command line", 0, ""});
  if (options.dimension < 1) problems.error({"command line", 0, "--dim"}, "must be at least 1");
  if (problems.hasErrors()) {
    std::cerr << problems.toString();
    return 1;
  }
  return options.study ? runStudy(options, settings) : runSingle(options, settings);
}

}  // namespace

void registerBenchGaCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<BenchGaOptions>();
  options->settings.good_solution_value = -std::numeric_limits<double>::infinity();
  options->settings.number_of_generations = 100;
  GaSettings& s = options->settings;
  CLI::App* command = app.add_subcommand(
      "bench-ga", "Run the GA or CMA-ES on an analytic problem (genes map to x = 10.24 g - 5.12)");
  command->add_option("--problem", options->problem, "sphere (sum x^2), rastrigin, ellipsoid or rosenbrock")
      ->check(CLI::IsMember({"sphere", "rastrigin", "ellipsoid", "rosenbrock"}))->capture_default_str();
  auto* optimiser = command->add_option("--optimiser", options->optimiser, "ga or cmaes")
                        ->check(CLI::IsMember({"ga", "cmaes"}))->capture_default_str();
  command->add_option("--dim", options->dimension, "genes per genome")->capture_default_str();
  auto* population = command->add_option("--population", s.number_of_individuals,
                                         "individuals per generation (cmaes: lambda; default 4 + floor(3 ln n))")
                         ->capture_default_str();
  command->add_option("--sigma0", s.cmaes.initial_step_size, "cmaes: initial step size in gene units")
      ->capture_default_str();
  command->add_option("--max-restarts", s.cmaes.max_restarts, "cmaes: IPOP restarts at most")->capture_default_str();
  command->add_flag("--no-restarts", [options](std::int64_t) { options->settings.cmaes.restarts = false; },
                    "cmaes: no IPOP restarts (the run ends when the search stalls)");
  command->add_option("--generations", s.number_of_generations, "maximum number of generations")
      ->capture_default_str();
  command->add_option("--seed", s.seed, "master seed")->capture_default_str();
  auto* selection = command->add_option("--selection", options->selection, "roulette or category")
                        ->check(CLI::IsMember({"roulette", "category"}));
  auto* crossover = command->add_option("--crossover", options->crossover,
                                        "linear, blend or fitness-proportioned")
                        ->check(CLI::IsMember({"linear", "blend", "fitness-proportioned"}));
  auto* mutation = command->add_option("--mutation", options->mutation, "static or dynamic")
                       ->check(CLI::IsMember({"static", "dynamic"}));
  command->add_option("--threads", options->threads, "worker threads (0 = every core)")
      ->capture_default_str();
  command->add_option("--selection-rate", s.selection_rate, "fraction copied (elitism)")
      ->capture_default_str();
  command->add_option("--discard-rate", s.discard_rate, "fraction replaced by random")
      ->capture_default_str();
  command->add_option("--mutation-probability", s.mutation_probability, "static probability")
      ->capture_default_str();
  command->add_option("--max-mutation-probability", s.max_mutation_probability, "Mp of eq. 3.7")
      ->capture_default_str();
  command->add_option("--min-mutation-probability", s.min_mutation_probability, "mp of eq. 3.7")
      ->capture_default_str();
  command->add_option("--normalizer", s.mutation_probability_normalizer, "RF of eq. 3.7")
      ->capture_default_str();
  command->add_option("--mutation-range", s.mutation_range, "a mutation adds U[-range, range]")
      ->capture_default_str();
  command->add_option("--first-generation-factor", s.first_generation_factor,
                      "the first generation is this much larger")->capture_default_str();
  command->add_option("--elite-similarity", s.elite_similarity_threshold,
                      "category selection: RMS gene distance below which an elite member leaves")
      ->capture_default_str();
  command->add_option("--good-solution", s.good_solution_value, "stop once best <= this");
  command->add_flag("--json", options->json, "print JSON");
  auto* study = command->add_flag("--study", options->study,
                                  "every selection x crossover x mutation over several seeds");
  study->excludes(selection)->excludes(crossover)->excludes(mutation)->excludes(optimiser);
  command->add_option("--study-seeds", options->study_seeds, "runs per combination in --study")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--threshold", options->threshold,
                      "--study: count evaluations until best <= this")->capture_default_str();
  auto* log = command->add_option("--log", options->log_path, "CSV log, one line per generation");
  auto* save = command->add_option("--generation-file", options->generation_path,
                                   "rewrite this generation file after every generation");
  auto* resume = command->add_option("--resume", options->resume_path,
                                     "continue from a generation file")->check(CLI::ExistingFile);
  command->add_option("--stop-after", options->stop_after,
                      "stop after this generation, as if interrupted (0 = never)");
  study->excludes(log)->excludes(save)->excludes(resume);
  command->callback([options, population, &context] {
    options->population_given = population->count() > 0;
    context.exit_code = runBenchGa(*options);
  });
}

}  // namespace gac::cli
