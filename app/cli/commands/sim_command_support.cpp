#include "app/cli/commands/sim_command_support.hpp"

#include <iostream>

#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"

namespace gac::cli {

int reportFailure(const Diagnostics& diagnostics) {
  std::cerr << diagnostics.toString();
  return 1;
}

std::optional<sim::Model> loadModel(const std::filesystem::path& path) {
  auto project = io::loadProject(path);
  if (!project) {
    reportFailure(project.diagnostics());
    return std::nullopt;
  }
  if (!project.diagnostics().items().empty()) std::cerr << project.diagnostics().toString();
  auto model = sim::compile(project.value());
  if (!model.diagnostics().items().empty()) std::cerr << model.diagnostics().toString();
  if (!model) return std::nullopt;
  return std::move(model).value();
}

}  // namespace gac::cli
