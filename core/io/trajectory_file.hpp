#pragma once
// A recorded trajectory as JSON (`gac simulate --trajectory OUT.json`): per frame the time,
// every body's world position and orientation, the COM, joint angles (degrees) and kinetic
// energy. See docs/simulation.md for the layout.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

inline constexpr int kTrajectoryFormatVersion = 1;

/// The file's JSON text.
std::string formatTrajectory(const sim::Trajectory& trajectory);
/// Parses the JSON text back (positions, orientations, COM, joint angles, energies, times).
Result<sim::Trajectory> parseTrajectory(std::string_view text, const std::string& file);
/// Writes the file atomically.
Diagnostics saveTrajectory(const std::filesystem::path& path, const sim::Trajectory& trajectory);
/// Reads and parses the file.
Result<sim::Trajectory> loadTrajectory(const std::filesystem::path& path);

}  // namespace gac::io
