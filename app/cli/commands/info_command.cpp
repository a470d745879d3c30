// `gac info PATH [--json]`: a project's bodies, joints, degrees of freedom, controlled
// joints, genome length, moving mass and duration.

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli/command.hpp"
#include "core/io/project_files.hpp"
#include "core/io/summary_json.hpp"
#include "core/model/project_summary.hpp"
#include "core/util/number_format.hpp"

namespace gac::cli {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string summaryText(const ProjectSummary& s, const std::string& path) {
  std::ostringstream out;
  std::string steps;
  for (double step : s.time_steps) steps += (steps.empty() ? "" : " + ") + formatNumber(step) + " s";
  out << "project:           " << (s.name.empty() ? "(unnamed)" : s.name) << "\n"
      << "path:              " << path << "\n"
      << "bodies:            " << s.bodies << " (" << s.static_bodies << " static)\n"
      << "revolute joints:   " << s.revolute_joints << " (DOF " << s.revolute_joints << ")\n"
      << "fixed joints:      " << s.fixed_joints << "\n"
      << "controlled joints: " << s.controlled_joints.size()
      << (s.controlled_joints.empty() ? "" : " (" + joined(s.controlled_joints) + ")") << "\n"
      << "time steps:        " << s.time_steps.size() << (steps.empty() ? "" : " (" + steps + ")") << "\n"
      << "duration:          " << formatNumber(s.duration) << " s\n"
      << "genome length:     " << s.genome_length << " (" << s.genome_layout << ")\n"
      << "total mass:        " << formatNumber(s.total_mass) << " kg (moving bodies)\n"
      << "goals:             " << s.position_goals << " position, " << s.velocity_goals << " velocity, "
      << s.key_poses << " key-poses\n";
  return out.str();
}

int info(const std::string& path, bool json) {
  const Result<Project> loaded = io::loadProject(path);
  std::cerr << loaded.diagnostics().toString();
  if (!loaded.ok()) {
    std::cerr << path << ": invalid project\n";
    return 1;
  }
  const ProjectSummary summary = summarizeProject(loaded.value());
  std::cout << (json ? io::summaryToJson(summary, path) : summaryText(summary, path));
  return 0;
}

}  // namespace

void registerInfoCommand(CLI::App& app, CommandContext& context) {
  struct Options {
    std::string path;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("info", "Summarize a project: bodies, joints, DOF, genome length, mass");
  command->add_option("PATH", options->path, "a .gac.json file, a folder holding one, or a thesis folder")->required();
  command->add_flag("--json", options->json, "print a JSON object (snake_case keys) instead of text");
  command->callback([options, &context] { context.exit_code = info(options->path, options->json); });
}

}  // namespace gac::cli
