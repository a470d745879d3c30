#pragma once
// Video of an animation: every evenly spaced frame drawn by the viewport's renderer with
// the camera following the character, piped to ffmpeg (core/export/video_encoder.hpp) for
// H.264 MP4 or GIF. Needs a current GL context.

#include <filesystem>
#include <functional>

#include "core/export/video_encoder.hpp"
#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::editor {

struct AnimationVideoOptions {
  exports::VideoSettings video;   // format, size, ffmpeg; fps comes from the trajectory
  bool ground = true;
  /// Called after each frame with (frames done, frames in all); returning false cancels
  /// (the output is left as it was).
  std::function<bool(int, int)> progress;
};

/// Renders every frame and encodes the video into `path` (atomically: a temporary file
/// renamed at the end). A cancelled export reports an error saying so.
Diagnostics writeAnimationVideo(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                                const sim::Trajectory& trajectory, const AnimationVideoOptions& options);

}  // namespace gac::editor
