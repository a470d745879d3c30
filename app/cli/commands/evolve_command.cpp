// `gac evolve PATH --out RUN_DIR`: evolves a project's animation headless, writing a
// resumable run directory (see docs/file-formats.md, "Run directory"). Ctrl-C stops after
// the generation in progress with everything written; --resume continues bit-identically.
// With --mpi, under mpirun, rank 0 does all that and every rank evaluates (docs/mpi.md).

#include <signal.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/command.hpp"
#include "app/cli/commands/evolve_progress.hpp"
#include "core/evolution/evolution_runner.hpp"
#include "core/evolution/farmed_problem.hpp"
#include "core/evolution/mpi/mpi_job.hpp"
#include "core/evolution/run_directory.hpp"
#include "core/evolution/run_ending.hpp"
#include "core/evolution/run_results.hpp"
#include "core/evolution/run_session.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/project_files.hpp"
#include "core/model/enum_names.hpp"

namespace gac::cli {

namespace {

struct EvolveOptions {
  std::string project_path;
  std::string run_dir;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  std::optional<int> generations;
  std::optional<int> population;
  std::optional<double> budget_seconds;  // wall clock of this session; the run stops after the generation that spends it
  std::optional<std::string> optimiser;
  bool resume = false;
  bool quiet = false;
  bool mpi = false;
};

void printText(const std::string& text) {
  if (text.empty()) return;
  std::cerr << text;
  if (text.back() != '\n') std::cerr << '\n';
}

void printDiagnostics(const Diagnostics& diagnostics) { printText(diagnostics.toString()); }

void applyOverrides(const EvolveOptions& options, Project& project) {
  GaSettings& ga = project.evolution.ga;
  if (options.seed) ga.seed = *options.seed;
  if (options.threads) ga.threads = *options.threads;
  if (options.generations) ga.number_of_generations = *options.generations;
  if (options.optimiser) ga.optimiser = *parseOptimiserKind(*options.optimiser);
  // --population sizes the optimiser that runs: the GA's individuals or CMA-ES's lambda.
  if (options.population) {
    if (ga.optimiser == OptimiserKind::Cmaes) ga.cmaes.population = *options.population;
    else ga.number_of_individuals = *options.population;
  }
}

// The project a new run starts from: PATH with the command line's overrides, its
// environment file made absolute so the run directory's copy works from anywhere.
std::optional<Project> loadNewProject(const EvolveOptions& options) {
  auto loaded = io::loadProject(options.project_path);
  printDiagnostics(loaded.diagnostics());
  if (!loaded) return std::nullopt;
  Project project = std::move(loaded).value();
  applyOverrides(options, project);
  evolution::makeEnvironmentFileAbsolute(project, io::projectFolder(options.project_path));
  return project;
}

// Blocks SIGINT and SIGTERM in this thread and every thread started after, so that the
// main loop can take them with sigtimedwait (no handler, no global flag).
sigset_t blockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

int runEvolve(const EvolveOptions& options) {
  // Before any thread starts (MPI's own too), so that only the main loop below takes them.
  const sigset_t stop_signals = blockStopSignals();
  std::unique_ptr<evolution::mpi::Job> job;
  if (options.mpi) {
    try {
      job = evolution::mpi::joinJob();
    } catch (const std::exception& error) {
      std::cerr << "gac evolve: --mpi: " << error.what() << "\n";
      return 1;
    }
    if (job->rank() != 0) {
      // The other ranks keep nothing: mpirun's SIGTERM may end them at once.
      pthread_sigmask(SIG_UNBLOCK, &stop_signals, nullptr);
      return job->serve(options.threads);
    }
  }
  const evolution::RunDirectory directory{options.run_dir};
  Result<evolution::PreparedRun> prepared = Result<evolution::PreparedRun>::failure({});
  if (options.resume) {
    prepared = evolution::prepareResumedRun(directory, [&](Project& project) {
      if (options.seed && *options.seed != project.evolution.ga.seed) {
        std::cerr << "gac evolve: --resume continues the run's seed " << project.evolution.ga.seed
                  << "; --seed " << *options.seed << " is ignored\n";
      }
      EvolveOptions overrides = options;
      overrides.seed.reset();
      applyOverrides(overrides, project);
    });
  } else {
    std::optional<Project> project = loadNewProject(options);
    if (project) prepared = evolution::prepareNewRun(std::move(*project), directory);
  }
  printDiagnostics(prepared.diagnostics());
  if (!prepared) {
    if (job) job->dismiss();
    return 1;
  }
  const evolution::PreparedRun& run = prepared.value();
  const Project* project = &run.project;
  const fitness::AnimationProblem* problem = run.problem.get();

  // Under MPI the other ranks' threads join this process's: one pool thread per slot.
  int threads = evolution::resolvedThreadCount(project->evolution.ga.threads);
  int pool_threads = threads;
  const ga::Problem* evaluated = problem;
  std::unique_ptr<evolution::RemoteSlots> remote;
  std::optional<evolution::FarmedProblem> farmed;
  if (job) {
    try {
      remote = job->openFarm(run, *problem);
    } catch (const std::exception& error) {
      printText(std::string("gac evolve: --mpi: ") + error.what());
      return 1;
    }
    evaluated = &farmed.emplace(*problem, static_cast<std::size_t>(threads), *remote);
    pool_threads = static_cast<int>(farmed->workerCount());
    threads = static_cast<int>(farmed->threadCount());
  }
  ga::GenerationStats session_start;
  if (run.resume_from) {
    session_start.generation = run.resume_from->population.generation;
    session_start.evaluations = run.resume_from->evaluations;
    session_start.seconds = run.resume_from->seconds;
  }
  const ProgressStyle style = chooseProgressStyle(stderr, options.quiet);
  EvolveProgress progress(style, project->evolution.ga.number_of_generations, stderr, session_start,
                          options.budget_seconds);
  evolution::RunnerOptions runner_options = evolution::runnerOptionsFor(run, pool_threads);
  runner_options.observers = {&progress};

  evolution::EvolutionRunner runner(*evaluated, std::move(runner_options));
  runner.start();
  const auto started = std::chrono::steady_clock::now();
  bool interrupted = false;
  bool budget_spent = false;
  while (true) {
    const auto status = runner.status();
    if (status.state == evolution::RunnerState::Finished || status.state == evolution::RunnerState::Failed) break;
    if (options.budget_seconds && !budget_spent && !interrupted &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >= *options.budget_seconds) {
      budget_spent = true;
      runner.requestStop();
      if (style != ProgressStyle::Quiet)
        std::cerr << (style == ProgressStyle::Bar ? "\n" : "") << "gac evolve: the time budget of "
                  << *options.budget_seconds << " s is spent; stopping after the current generation (--resume goes on)\n";
    }
    timespec timeout{0, 100'000'000};  // 0.1 s
    const int signal = sigtimedwait(&stop_signals, nullptr, &timeout);
    if (signal != SIGINT && signal != SIGTERM) continue;
    if (job && signal == SIGTERM) {
      // mpirun's way to end the job: the generation in progress cannot finish.
      std::cerr << "\ngac evolve: mpirun ended the job (a rank failed or was killed, or the job was interrupted; "
                   "mpirun says which); "
                << directory.root.string() << " keeps every complete generation (the latest reported: "
                << status.generation << "): continue with --resume\n";
      std::_Exit(1);
    }
    if (interrupted) {
      // A second Ctrl-C: leave at once. The generation file is always whole, so the run
      // directory can still be resumed.
      std::cerr << "\ngac evolve: stopped at once; continue with --resume\n";
      std::_Exit(130);
    }
    interrupted = true;
    runner.requestStop();
    if (style != ProgressStyle::Quiet)
      std::cerr << (style == ProgressStyle::Bar ? "\n" : "")
                << "gac evolve: stopping after the current generation (Ctrl-C again to stop at once)...\n";
  }
  try {
    runner.wait();
  } catch (const std::exception& failure) {
    progress.finish();
    std::cerr << "gac evolve: the run failed: " << failure.what() << "\n";
    return 1;
  }
  progress.finish();
  if (const auto& end = runner.status().ending; end && !options.quiet)
    std::printf("run ended: %s\n", evolution::describeRunEnding(*end).c_str());
  // The stop signals stay blocked: the results below are written whatever the user presses.
  printText(runner.status().warnings);

  const auto snapshot = runner.snapshot();
  if (!snapshot) {
    std::cerr << "gac evolve: stopped before the first generation was evaluated\n";
    return 1;
  }
  auto summary = evolution::writeRunResults(
      *run.best, *project, *snapshot, directory, threads,
      (interrupted || budget_spent) && snapshot->stats.generation < snapshot->settings.number_of_generations);
  printDiagnostics(summary.diagnostics());
  if (!summary) return 1;
  if (!options.quiet) {
    std::printf("best fitness %.6g", summary->best_fitness);
    if (summary->final_error_percent) std::printf(", final error %.3g%%", *summary->final_error_percent);
    std::printf(" after %d generations (%.1f evaluations/s on %d threads", summary->generations,
                summary->evaluations_per_second, summary->threads);
    if (job) std::printf(" in %d MPI processes", job->size());
    std::printf(")\n");
    std::printf("run directory: %s (summary.json, best.genome.json, log.csv, generation)\n",
                directory.root.string().c_str());
  }
  return 0;
}

}  // namespace

void registerEvolveCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<EvolveOptions>();
  CLI::App* command = app.add_subcommand("evolve", "Evolve a project's animation headless into a run directory");
  command->add_option("PATH", options->project_path, "Project: a .gac.json file or a thesis folder")->required();
  command->add_option("--out", options->run_dir, "Run directory to write (or, with --resume, to continue)")
      ->required();
  command->add_option("--seed", options->seed, "Master seed (overrides the project's)");
  command->add_option("--threads", options->threads, "Worker threads (0 = every core); with --mpi, of each rank")->check(CLI::NonNegativeNumber);
  command->add_option("--generations", options->generations, "Number of generations")->check(CLI::PositiveNumber);
  command->add_option("--population", options->population,
                      "Individuals per generation (cmaes: lambda, at least 2)")->check(CLI::PositiveNumber);
  command->add_option("--budget-seconds", options->budget_seconds,
                      "Stop after the generation during which this many seconds of wall clock have passed")
      ->check(CLI::PositiveNumber);
  command->add_option("--optimiser", options->optimiser, "ga (the thesis' GA) or cmaes (overrides evolution.optimiser)")
      ->check(optimiserName());
  command->add_flag("--resume", options->resume, "Continue the run in --out from its generation file");
  command->add_flag("--quiet", options->quiet, "No progress output");
  command->add_flag("--mpi", options->mpi,
                    "Under mpirun: rank 0 evolves and writes --out, every rank evaluates on --threads threads "
                    "(docs/mpi.md)");
  command->callback([options, &context] { context.exit_code = runEvolve(*options); });
}

}  // namespace gac::cli
