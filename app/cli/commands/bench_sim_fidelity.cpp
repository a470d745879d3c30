#include "app/cli/commands/bench_sim_fidelity.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/commands/sim_command_support.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/simulation_report.hpp"
#include "core/sim/joint_separation.hpp"
#include "core/sim/random_genome.hpp"
#include "core/util/rank_correlation.hpp"

namespace gac::cli {

namespace {

using Problem = std::shared_ptr<const fitness::AnimationProblem>;

/// One genome's outcome at one setting.
struct Outcome {
  double fitness = 0.0;
  double limit_violation_deg = 0.0;
  double joint_separation = 0.0;
  bool blew_up = false;
  std::optional<double> final_error_percent;
};

/// Every outcome of one setting and the CPU seconds they took.
struct SettingRun {
  std::vector<Outcome> outcomes;
  double cpu_seconds = 0.0;
};

Outcome evaluate(const fitness::AnimationProblem& problem, std::span<const double> genome, sim::SimState& state) {
  const fitness::AnimationEvaluation evaluation = problem.evaluate(genome, state);
  return {evaluation.valuation.fitness, evaluation.simulation.max_joint_limit_violation_deg,
          sim::maxJointSeparation(problem.model(), evaluation.simulation.final_frame), evaluation.valuation.blew_up,
          evaluation.valuation.final_error_percent};
}

/// Evaluates `genomes` random genomes (seeds 1..genomes, as bench-sim) on `threads` threads.
SettingRun runRandomGenomes(const fitness::AnimationProblem& problem, int genomes, int threads) {
  SettingRun run;
  run.outcomes.resize(static_cast<std::size_t>(genomes));
  std::atomic<int> next{0};
  std::vector<double> cpu(static_cast<std::size_t>(threads), 0.0);
  auto worker = [&](int thread) {
    const double start = threadCpuSeconds();
    const auto state = problem.makeState();
    for (int index = next++; index < genomes; index = next++)
      run.outcomes[static_cast<std::size_t>(index)] =
          evaluate(problem, sim::randomGenome(problem.dimension(), static_cast<std::uint64_t>(index) + 1), *state);
    cpu[static_cast<std::size_t>(thread)] = threadCpuSeconds() - start;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& thread : pool) thread.join();
  for (double seconds : cpu) run.cpu_seconds += seconds;
  return run;
}

std::optional<Problem> makeProblem(const Project& project) {
  auto problem = fitness::AnimationProblem::create(project);
  if (!problem.diagnostics().items().empty()) std::cerr << problem.diagnostics().toString();
  if (!problem) return std::nullopt;
  return problem.value();
}

void printSetting(const char* label, const Scene& scene, const SettingRun& run) {
  double worst_violation = 0.0, worst_separation = 0.0;
  int blow_ups = 0;
  for (const Outcome& outcome : run.outcomes) {
    worst_violation = std::max(worst_violation, outcome.limit_violation_deg);
    worst_separation = std::max(worst_separation, outcome.joint_separation);
    blow_ups += outcome.blew_up ? 1 : 0;
  }
  std::printf("%-9s step 1/%.0f s, %d iterations: %.1f evaluations per CPU second, worst joint-limit violation %.3f deg, "
              "worst joint separation %.2g, %d blow-up(s)\n",
              label, 1.0 / scene.physics_step, scene.solver_iterations,
              static_cast<double>(run.outcomes.size()) / run.cpu_seconds, worst_violation, worst_separation, blow_ups);
}

/// Prints one criterion's line; returns whether it holds.
bool criterion(bool holds, const std::string& text) {
  std::printf("  %s %s\n", holds ? "ok  " : "FAIL", text.c_str());
  return holds;
}

/// A physics setting to compare: its scene and the problem built with it.
struct Setting {
  const Scene& scene;
  const fitness::AnimationProblem& problem;
};

/// The random genomes' criteria: the candidate ranks them as the reference does, keeps
/// joints together and within limits, and blows up no more often.
bool randomGenomesAgree(const FidelityOptions& options, const Setting& candidate, const Setting& reference) {
  const SettingRun ours = runRandomGenomes(candidate.problem, options.genomes, options.threads);
  const SettingRun theirs = runRandomGenomes(reference.problem, options.genomes, options.threads);
  std::printf("%s: %d random genomes (seeds 1-%d)\n", options.path.c_str(), options.genomes, options.genomes);
  printSetting("candidate", candidate.scene, ours);
  printSetting("reference", reference.scene, theirs);

  std::vector<double> fitness_ours, fitness_theirs;
  double worst_violation = 0.0, worst_separation = 0.0;
  int extra_blow_ups = 0;
  for (std::size_t i = 0; i < ours.outcomes.size(); ++i) {
    fitness_ours.push_back(ours.outcomes[i].fitness);
    fitness_theirs.push_back(theirs.outcomes[i].fitness);
    worst_violation = std::max(worst_violation, ours.outcomes[i].limit_violation_deg);
    worst_separation = std::max(worst_separation, ours.outcomes[i].joint_separation);
    if (ours.outcomes[i].blew_up && !theirs.outcomes[i].blew_up) ++extra_blow_ups;
  }
  const double rho = spearmanCorrelation(fitness_ours, fitness_theirs);
  char line[256];
  bool pass = true;
  std::snprintf(line, sizeof line, "Spearman rank correlation of fitness %.4f (at least %.2f)", rho,
                kMinRankCorrelation);
  pass &= criterion(rho >= kMinRankCorrelation, line);
  std::snprintf(line, sizeof line, "worst joint-limit violation %.3f deg (at most %.0f)", worst_violation,
                kMaxLimitViolationDeg);
  pass &= criterion(worst_violation <= kMaxLimitViolationDeg, line);
  std::snprintf(line, sizeof line, "worst joint separation %.2g units (at most %.0e)", worst_separation,
                kMaxJointSeparation);
  pass &= criterion(worst_separation <= kMaxJointSeparation, line);
  std::snprintf(line, sizeof line, "%d blow-up(s) the reference does not have (none allowed)", extra_blow_ups);
  pass &= criterion(extra_blow_ups == 0, line);
  return pass;
}

}  // namespace

int runFidelity(const FidelityOptions& options) {
  // --genomes 0 leaves out the random genomes: only the evolved ones given with --best.
  const bool genomes_valid = options.genomes >= 2 || (options.genomes == 0 && !options.best_genomes.empty());
  if (!genomes_valid || options.threads < 1 || options.threads > 256 ||
      (options.physics_step && !(*options.physics_step > 0.0)) ||
      (options.solver_iterations && *options.solver_iterations < 1)) {
    std::cerr << "--fidelity needs --genomes >= 2 (or 0 with --best), --threads in [1, 256], a positive "
                 "--physics-step and --solver-iterations >= 1\n";
    return 2;
  }
  const auto project = loadProjectFile(options.path);
  if (!project) return 1;
  Project candidate = *project;
  if (options.physics_step) candidate.scene.physics_step = *options.physics_step;
  if (options.solver_iterations) candidate.scene.solver_iterations = *options.solver_iterations;
  Project reference = *project;
  reference.scene.physics_step = kReferencePhysicsStep;
  reference.scene.solver_iterations = kReferenceSolverIterations;
  reference.scene.robust_steps.clear();  // the reference is one simulation at its own step
  const auto candidate_problem = makeProblem(candidate);
  const auto reference_problem = makeProblem(reference);
  if (!candidate_problem || !reference_problem) return 1;

  std::vector<std::vector<double>> best;
  for (const std::string& file : options.best_genomes) {
    auto genome = io::readGenomeInput(file);
    if (!genome) return reportFailure(genome.diagnostics());
    if (genome.value().size() != (*candidate_problem)->dimension()) {
      std::cerr << file << ": the genome has " << genome.value().size() << " genes, the project needs "
                << (*candidate_problem)->dimension() << "\n";
      return 1;
    }
    best.push_back(std::move(genome).value());
  }

  bool pass = options.genomes == 0 || randomGenomesAgree(options, {candidate.scene, **candidate_problem},
                                                         {reference.scene, **reference_problem});

  char line[256];
  const auto candidate_state = (*candidate_problem)->makeState();
  const auto reference_state = (*reference_problem)->makeState();
  for (std::size_t k = 0; k < best.size(); ++k) {
    const Outcome mine = evaluate(**candidate_problem, best[k], *candidate_state);
    const Outcome at_reference = evaluate(**reference_problem, best[k], *reference_state);
    if (!mine.final_error_percent || !at_reference.final_error_percent) {
      std::cerr << options.best_genomes[k] << ": the project has no final target, so no final error to compare\n";
      return 1;
    }
    std::snprintf(line, sizeof line, "%s: final error %.2f %% here, %.2f %% at the reference (at most %.0fx)",
                  options.best_genomes[k].c_str(), *mine.final_error_percent, *at_reference.final_error_percent,
                  kMaxBestErrorRatio);
    pass &= criterion(*at_reference.final_error_percent <= kMaxBestErrorRatio * *mine.final_error_percent, line);
  }
  std::printf("%s\n", pass ? "fidelity kept" : "fidelity NOT kept");
  return pass ? 0 : 1;
}

}  // namespace gac::cli
