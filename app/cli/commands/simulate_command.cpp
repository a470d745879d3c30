// `gac simulate PATH`: one evaluation of a genome on a project, optionally recording the
// trajectory and saving or loading the environment state.

#include <chrono>
#include <iostream>
#include <optional>
#include <string>

#include "app/cli/command.hpp"
#include "app/cli/commands/sim_command_support.hpp"
#include "core/util/hashing.hpp"
#include "core/io/environment_state_file.hpp"
#include "core/io/simulation_report.hpp"
#include "core/io/trajectory_file.hpp"
#include "core/sim/random_genome.hpp"
#include "core/sim/simulate.hpp"

namespace gac::cli {

namespace {

struct SimulateOptions {
  std::string path;
  std::string genome_file;
  std::optional<std::uint64_t> random_seed;
  std::optional<double> seconds;
  std::string trajectory_file;
  std::string save_state_file;
  std::string load_state_file;
  bool continue_animation = false;
  bool json = false;
};

int runSimulate(const SimulateOptions& options) {
  const auto model = loadModel(options.path);
  if (!model) return 1;
  const sim::Model& m = *model;

  std::vector<double> genome(m.genomeLength(), 0.0);  // no genome: every amplitude at its minimum
  if (!options.genome_file.empty()) {
    auto read = io::readGenomeInput(options.genome_file);
    if (!read) return reportFailure(read.diagnostics());
    if (read.value().size() != m.genomeLength()) {
      std::cerr << options.genome_file << ": genome has " << read.value().size() << " genes, the project needs "
                << m.genomeLength() << " (gac info explains the genome length)\n";
      return 1;
    }
    genome = std::move(read).value();
  } else if (options.random_seed) {
    genome = sim::randomGenome(m.genomeLength(), *options.random_seed);
  }
  if (options.seconds && !(*options.seconds > 0.0 && *options.seconds <= 1e5)) {
    std::cerr << "--seconds must be in (0, 100000], got " << *options.seconds << "\n";
    return 1;
  }

  const auto start = std::chrono::steady_clock::now();
  sim::SimState state(m);
  sim::SimOptions sim_options;
  if (!options.load_state_file.empty()) {
    auto loaded = io::loadEnvironmentState(options.load_state_file);
    if (!loaded) return reportFailure(loaded.diagnostics());
    const Diagnostics problems = state.setStartState(loaded.value(), options.load_state_file);
    if (problems.hasErrors()) return reportFailure(problems);
    if (options.continue_animation) sim_options.clock_start = loaded.value().time;
  }
  sim_options.seconds = options.seconds;
  sim_options.record_trajectory = !options.trajectory_file.empty();
  const sim::SimResult result = sim::simulate(m, genome, state, sim_options);
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (result.trajectory) {
    const Diagnostics written = io::saveTrajectory(options.trajectory_file, *result.trajectory);
    if (written.hasErrors()) return reportFailure(written);
  }
  if (!options.save_state_file.empty()) {
    sim::EnvironmentState end = state.captureState();
    end.time += sim_options.clock_start;  // a continued animation's file carries the animation's time
    const Diagnostics written = io::saveEnvironmentState(options.save_state_file, end);
    if (written.hasErrors()) return reportFailure(written);
  }

  io::SimulationReport report;
  report.state_hash = state.stateHash();
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    report.final_positions.emplace_back(m.bodies[b].name, result.final_frame.positions[b]);
  report.max_joint_limit_violation_deg = result.max_joint_limit_violation_deg;
  report.blew_up = result.blew_up;
  report.blow_up_reason = result.blow_up_reason;
  report.non_foot_ground_contacts = result.non_foot_ground_contacts;
  report.steps = result.steps;
  report.simulated_seconds = result.final_frame.time;
  report.wall_seconds = wall_seconds;
  if (options.json) {
    std::cout << io::formatSimulationReport(report);
    return 0;
  }
  std::cout << "simulated " << report.simulated_seconds << " s (" << report.steps << " steps) in " << wall_seconds
            << " s wall\n";
  if (result.blew_up) std::cout << "BLEW UP: " << result.blow_up_reason << "\n";
  std::cout << "max joint-limit violation: " << report.max_joint_limit_violation_deg << " deg\n"
            << "control ticks with a non-foot body on the ground: " << report.non_foot_ground_contacts << "\n";
  for (const auto& [name, p] : report.final_positions)
    std::cout << "  " << name << ": " << p.x << " " << p.y << " " << p.z << "\n";
  std::cout << "state hash: " << toHex(report.state_hash) << "\n";
  return 0;
}

}  // namespace

void registerSimulateCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand("simulate", "Simulate one genome on a project and report the outcome");
  command->add_option("path", options->path, "project: NAME.gac.json, its folder, or a thesis XML folder")->required();
  auto* genome = command->add_option("--genome", options->genome_file, "genome file: {\"genome\": [...]} or a list");
  auto* random = command->add_option("--random-genome", options->random_seed, "use a random genome from this seed");
  genome->excludes(random);
  command->add_option("--seconds", options->seconds, "simulated seconds (default: the task's duration)");
  command->add_option("--trajectory", options->trajectory_file, "write the trajectory (JSON) here");
  command->add_option("--save-state", options->save_state_file, "write the environment state at the last frame here");
  auto* load = command->add_option("--load-state", options->load_state_file, "start from this environment state file");
  command
      ->add_flag("--continue-animation", options->continue_animation,
                 "with --load-state: the controller's clock goes on from the state's time (default: starts at 0)")
      ->needs(load);
  command->add_flag("--json", options->json, "print one JSON object");
  command->callback([options, &context] { context.exit_code = runSimulate(*options); });
}

}  // namespace gac::cli
