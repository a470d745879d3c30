// `gac validate PATH...`: loads each project (a .gac.json, a folder holding one, or a thesis
// folder) and prints every problem as FILE:LINE: ELEMENT: message. Then it does all that
// `gac simulate` and `gac evolve` do before their first step (compile the model, build the
// valuation plan, read the start state file), so a project it calls valid runs. Exit 0 when
// all are valid, 1 when any is not, 2 for usage errors.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command.hpp"
#include "core/evolution/run_session.hpp"
#include "core/io/project_files.hpp"

namespace gac::cli {

namespace {

/// "1 error", "2 errors"; `many` is the plural when it is not word + "s".
std::string plural(std::size_t count, const std::string& word, const std::string& many = "") {
  return std::to_string(count) + " " + (count == 1 ? word : many.empty() ? word + "s" : many);
}

/// Validates one path, printing its problems and a verdict line; true when valid.
bool validateOne(const std::string& path, bool quiet) {
  Result<Project> loaded = io::loadProject(path);
  Diagnostics diagnostics = loaded.diagnostics();
  bool valid = loaded.ok();
  if (valid) {
    // As `gac evolve` prepares a run: the start state file is named relative to the project.
    Project project = loaded.value();
    evolution::makeEnvironmentFileAbsolute(project, io::projectFolder(path));
    const auto problem = evolution::createRunProblem(project);
    diagnostics.append(problem.diagnostics());
    valid = problem.ok();
  }
  if (!quiet || !valid) std::cout << diagnostics.toString();
  const std::size_t warnings = diagnostics.items().size() - diagnostics.errorCount();
  if (!valid) {
    std::cout << path << ": invalid (" << plural(diagnostics.errorCount(), "error") << ", "
              << plural(warnings, "warning") << ")\n";
    return false;
  }
  const Project& project = loaded.value();
  std::cout << path << ": valid (" << plural(project.structure.bodies.size(), "body", "bodies")
            << ", " << plural(project.structure.hinges.size() + project.structure.fixed_joints.size(), "joint")
            << ", genome length " << project.task.genomeLength() << ", " << plural(warnings, "warning") << ")\n";
  return true;
}

}  // namespace

void registerValidateCommand(CLI::App& app, CommandContext& context) {
  struct Options {
    std::vector<std::string> paths;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "validate", "Check projects: a .gac.json file, a folder holding one, or a thesis folder (Structure.xml, ...)");
  command->add_option("PATH", options->paths, "projects to check")->required();
  command->add_flag("-q,--quiet", options->quiet, "print warnings only for projects that are invalid");
  command->callback([options, &context] {
    bool all_valid = true;
    for (const std::string& path : options->paths) all_valid = validateOne(path, options->quiet) && all_valid;
    context.exit_code = all_valid ? 0 : 1;
  });
}

}  // namespace gac::cli
