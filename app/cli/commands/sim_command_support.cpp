#include "app/cli/commands/sim_command_support.hpp"

#include <time.h>

#include <iostream>

#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"

namespace gac::cli {

int reportFailure(const Diagnostics& diagnostics) {
  std::cerr << diagnostics.toString();
  return 1;
}

std::optional<Project> loadProjectFile(const std::filesystem::path& path) {
  auto project = io::loadProject(path);
  if (!project) {
    reportFailure(project.diagnostics());
    return std::nullopt;
  }
  if (!project.diagnostics().items().empty()) std::cerr << project.diagnostics().toString();
  return std::move(project).value();
}

std::optional<sim::Model> compileModel(const Project& project) {
  auto model = sim::compile(project);
  if (!model.diagnostics().items().empty()) std::cerr << model.diagnostics().toString();
  if (!model) return std::nullopt;
  return std::move(model).value();
}

std::optional<sim::Model> loadModel(const std::filesystem::path& path) {
  const auto project = loadProjectFile(path);
  if (!project) return std::nullopt;
  return compileModel(*project);
}

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace gac::cli
