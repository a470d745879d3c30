#pragma once
// An animation as CSV for spreadsheets and other tools: a header row, then one row per
// frame with the time, every hinge angle (degrees), every body's position and orientation
// quaternion and the centre of mass. See docs/export.md.

#include <filesystem>
#include <string>

#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

/// The CSV text (header row first, "\n" line ends); positions times `unit_scale`.
std::string formatAnimationCsv(const sim::Model& model, const sim::Trajectory& trajectory, double unit_scale = 1.0);

/// Writes formatAnimationCsv() to `path` atomically.
Diagnostics writeAnimationCsv(const std::filesystem::path& path, const sim::Model& model,
                              const sim::Trajectory& trajectory, double unit_scale = 1.0);

}  // namespace gac::exports
