#pragma once
// Shared by the simulation commands: loading a project into a Model, printing diagnostics,
// timing threads by their CPU use.

#include <filesystem>
#include <optional>

#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::cli {

/// Loads the project at `path`; prints every problem to stderr (warnings too).
std::optional<Project> loadProjectFile(const std::filesystem::path& path);

/// Compiles `project`; prints every problem to stderr (warnings too).
std::optional<sim::Model> compileModel(const Project& project);

/// Loads and compiles the project at `path`; prints every problem to stderr (warnings too).
std::optional<sim::Model> loadModel(const std::filesystem::path& path);

/// Prints `diagnostics` to stderr and returns exit code 1.
int reportFailure(const Diagnostics& diagnostics);

/// CPU seconds the calling thread has used (other programs on the machine do not count).
double threadCpuSeconds();

}  // namespace gac::cli
