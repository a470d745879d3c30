#pragma once
// The environment state file (thesis Save_environment_at_last_frame / Load_environment):
// JSON holding every dynamic body's pose and velocities, every hinge's angle and speed, and
// every contact manifold's points (Bullet's contact cache).
// Numbers are written so that they read back to the same bits. See docs/simulation.md.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/sim/environment_state.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// Version 2 added the contact manifolds; version 1 files still load.
inline constexpr int kEnvironmentStateFormatVersion = 2;

/// The file's JSON text.
std::string formatEnvironmentState(const sim::EnvironmentState& state);
/// Parses the JSON text; every problem names `file`, the line and the entry.
Result<sim::EnvironmentState> parseEnvironmentState(std::string_view text, const std::string& file);
/// Writes the file atomically.
Diagnostics saveEnvironmentState(const std::filesystem::path& path, const sim::EnvironmentState& state);
/// Reads and parses the file (checking it against a model is sim::checkEnvironmentState's job).
Result<sim::EnvironmentState> loadEnvironmentState(const std::filesystem::path& path);

}  // namespace gac::io
