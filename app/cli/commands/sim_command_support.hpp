#pragma once
// Shared by the simulation commands: loading a project into a Model, printing diagnostics.

#include <filesystem>
#include <optional>

#include "core/sim/model.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::cli {

/// Loads and compiles the project at `path`; prints every problem to stderr (warnings too).
std::optional<sim::Model> loadModel(const std::filesystem::path& path);

/// Prints `diagnostics` to stderr and returns exit code 1.
int reportFailure(const Diagnostics& diagnostics);

}  // namespace gac::cli
