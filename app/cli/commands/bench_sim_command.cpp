// `gac bench-sim PATH`: evaluations of random genomes per second, each thread with its own world.

#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/command.hpp"
#include "app/cli/commands/sim_command_support.hpp"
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
};

using Clock = std::chrono::steady_clock;

/// CPU seconds the calling thread has used (other programs on the machine do not count).
double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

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
  const auto model = loadModel(options.path);
  if (!model) return 1;
  const sim::Model& m = *model;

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
    sim::SimState state(m);
    for (int index = next++; index < options.evaluations; index = next++) {
      const sim::SimResult result = sim::simulate(m, sim::randomGenome(m.genomeLength(), index + 1), state);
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
  CLI::App* command = app.add_subcommand("bench-sim", "Measure simulation throughput on random genomes");
  command->add_option("path", options->path, "project: NAME.gac.json, its folder, or a thesis XML folder")->required();
  command->add_option("--evaluations", options->evaluations, "number of evaluations (default 20)");
  command->add_option("--threads", options->threads, "worker threads, each with its own world (default 1)");
  command->add_flag("--json", options->json, "print one JSON object");
  command->callback([options, &context] { context.exit_code = runBenchSim(*options); });
}

}  // namespace gac::cli
