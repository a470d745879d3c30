#pragma once
// Writing an animation in one of the file formats core draws itself: CSV, glTF, GLB, BVH.
// (Video and filmstrips need the editor's renderer, plots a run's log: see export_format.hpp.)

#include <filesystem>
#include <string>

#include "core/export/export_format.hpp"
#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

struct AnimationFileOptions {
  double unit_scale = 1.0;  // multiplies every length
  bool ground = true;       // glTF: the ground plane
};

/// True for the formats writeAnimationFile() handles.
bool isAnimationFileFormat(ExportFormat format);

/// Writes `trajectory` of `project` (compiled as `model`) to `path` atomically.
Diagnostics writeAnimationFile(ExportFormat format, const std::filesystem::path& path, const Project& project,
                               const sim::Model& model, const sim::Trajectory& trajectory,
                               const AnimationFileOptions& options = {});

}  // namespace gac::exports
