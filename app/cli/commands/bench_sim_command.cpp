// `gac bench-sim PATH`: evaluations of random genomes per second, each thread with its own world;
// with --fidelity, how a physics setting ranks genomes against the reference setting.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/command.hpp"
#include "app/cli/commands/bench_sim_fidelity.hpp"
#include "app/cli/commands/sim_command_support.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/simulation_report.hpp"
#include "core/sim/random_genome.hpp"
#include "core/sim/simulate.hpp"

namespace gac::cli {

namespace {

struct BenchSimOptions {
  std::string path;
  int evaluations = 20;
  int threads = 1;
  bool json = false;
  bool valuation = false;                 // evaluate as the evolution does (valued, fallen walkers end early)
  std::optional<double> physics_step;     // overrides the project's
  std::optional<int> solver_iterations;   // overrides the project's
};

using Clock = std::chrono::steady_clock;

/// Mean time (microseconds) to rebuild the world at its start state.
double measureSetup(const sim::Model& model) {
  sim::SimState state(model);
  constexpr int kResets = 50;
  const auto start = Clock::now();
  for (int i = 0; i < kResets; ++i) state.reset();
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count() / kResets;
}

int runBenchSim(const BenchSimOptions& options) {
  if (options.evaluations < 1 || options.threads < 1 || options.threads > 256) {
    std::cerr << "--evaluations must be at least 1 and --threads in [1, 256]\n";
    return 2;
  }
  if ((options.physics_step && !(*options.physics_step > 0.0)) ||
      (options.solver_iterations && *options.solver_iterations < 1)) {
    std::cerr << "--physics-step must be positive and --solver-iterations at least 1\n";
    return 2;
  }
  auto project = loadProjectFile(options.path);
  if (!project) return 1;
  if (options.physics_step) project->scene.physics_step = *options.physics_step;
  if (options.solver_iterations) project->scene.solver_iterations = *options.solver_iterations;
  auto problem = fitness::AnimationProblem::create(*project);
  if (!problem.diagnostics().items().empty()) std::cerr << problem.diagnostics().toString();
  if (!problem) return 1;
  const fitness::AnimationProblem& valued = *problem.value();
  const sim::Model& m = valued.model();

  io::SimulationBenchReport report;
  report.evaluations = options.evaluations;
  report.threads = options.threads;
  report.setup_microseconds = measureSetup(m);

  std::atomic<int> next{0};
  std::atomic<std::int64_t> steps{0};
  std::atomic<int> blow_ups{0};
  std::mutex cpu_mutex;
  double cpu_seconds = 0.0;
  auto worker = [&] {
    const double cpu_start = threadCpuSeconds();
    const auto state = valued.makeState();
    for (int index = next++; index < options.evaluations; index = next++) {
      const std::vector<double> genome = sim::randomGenome(m.genomeLength(), index + 1);
      const sim::SimResult result =
          options.valuation ? valued.evaluate(genome, *state).simulation : sim::simulate(m, genome, *state);
      steps += result.steps;
      if (result.blew_up) ++blow_ups;
    }
    const std::lock_guard lock(cpu_mutex);
    cpu_seconds += threadCpuSeconds() - cpu_start;
  };
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (int t = 1; t < options.threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& thread : threads) thread.join();
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  report.evaluations_per_second = options.evaluations / report.wall_seconds;
  report.microseconds_per_step =
      steps > 0 ? report.wall_seconds * 1e6 * options.threads / static_cast<double>(steps.load()) : 0.0;
  report.blow_ups = blow_ups;
  report.cpu_seconds = cpu_seconds;
  report.evaluations_per_cpu_second = options.evaluations / cpu_seconds;

  if (options.json) {
    std::cout << io::formatSimulationBenchReport(report);
    return 0;
  }
  std::cout << report.evaluations << " evaluations on " << report.threads << " thread(s) in " << report.wall_seconds
            << " s: " << report.evaluations_per_second << " evaluations/s, " << report.microseconds_per_step
            << " us per physics step, world set-up " << report.setup_microseconds << " us, " << report.blow_ups
            << " blow-up(s); " << report.evaluations_per_cpu_second << " evaluations per CPU second\n";
  return 0;
}

}  // namespace

void registerBenchSimCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<BenchSimOptions>();
  auto fidelity = std::make_shared<FidelityOptions>();
  auto compare = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("bench-sim", "Measure simulation throughput on random genomes");
  command->add_option("path", options->path, "project: NAME.gac.json, its folder, or a thesis XML folder")->required();
  command->add_option("--evaluations", options->evaluations, "number of evaluations (default 20)");
  command->add_option("--threads", options->threads, "worker threads, each with its own world (default 1)");
  command->add_option("--physics-step", options->physics_step, "physics step in seconds instead of the project's");
  command->add_option("--solver-iterations", options->solver_iterations, "solver iterations instead of the project's");
  command->add_flag("--valuation", options->valuation,
                    "value every animation as the evolution does (a fallen walker ends early when the task says so)");
  command->add_flag("--json", options->json, "print one JSON object");
  command->add_flag("--fidelity", *compare,
                    "compare the setting with the reference (1/960 s, 50 iterations) on random genomes; exit 1 "
                    "unless it ranks them alike and keeps joints and limits");
  command->add_option("--genomes", fidelity->genomes,
                      "--fidelity: random genomes to compare (default 200; 0 with --best: only the evolved genomes)");
  command->add_option("--best", fidelity->best_genomes,
                      "--fidelity: evolved genome files whose final error must stay within 2x at the reference");
  command->callback([options, fidelity, compare, &context] {
    if (!*compare) {
      context.exit_code = runBenchSim(*options);
      return;
    }
    fidelity->path = options->path;
    fidelity->threads = options->threads;
    fidelity->physics_step = options->physics_step;
    fidelity->solver_iterations = options->solver_iterations;
    context.exit_code = runFidelity(*fidelity);
  });
}

}  // namespace gac::cli
