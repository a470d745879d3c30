#pragma once
// Video of an animation: every evenly spaced frame drawn by the viewport's renderer with
// the camera following the character, piped to ffmpeg (core/export/video_encoder.hpp) for
// H.264 MP4 or GIF. Needs a current GL context. AnimationVideoWriter goes a frame at a
// time (the editor renders a few per window frame, with a progress bar and Cancel);
// writeAnimationVideo() does it all in one call (`gac export`).

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/export/video_encoder.hpp"
#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"
#include "editor/render/animation_frame_renderer.hpp"
#include "editor/render/follow_camera.hpp"

namespace gac::editor {

struct AnimationVideoOptions {
  exports::VideoSettings video;   // format, size, ffmpeg; fps comes from the trajectory
  bool ground = true;
  /// Called after each frame with (frames done, frames in all); returning false cancels
  /// (the output is left as it was).
  std::function<bool(int, int)> progress;
};

class AnimationVideoWriter {
 public:
  /// Sets up the renderer and ffmpeg (for a GIF, its palette from sample frames). The
  /// project, model and trajectory must outlive the writer.
  static Result<std::unique_ptr<AnimationVideoWriter>> start(const std::filesystem::path& path, const Project& project,
                                                             const sim::Model& model, const sim::Trajectory& trajectory,
                                                             const AnimationVideoOptions& options);
  /// Renders and sends the next frame; false when ffmpeg stopped reading (finish() says why).
  bool writeNextFrame();
  bool allFramesWritten() const { return next_ >= frames_.size(); }
  int framesDone() const { return static_cast<int>(next_); }
  int framesTotal() const { return static_cast<int>(frames_.size()); }
  /// Waits for ffmpeg and puts the file in place.
  Diagnostics finish() { return encoder_->finish(); }
  /// Stops ffmpeg; no file is written.
  void cancel() { encoder_->cancel(); }

 private:
  AnimationVideoWriter(const Project& project, const sim::Trajectory& trajectory) : project_(project), trajectory_(trajectory) {}

  const Project& project_;
  const sim::Trajectory& trajectory_;
  std::vector<std::size_t> frames_;  // the evenly spaced frames
  std::size_t next_ = 0;
  bool ground_ = true;
  FollowCamera camera_;
  AnimationFrameRenderer renderer_;
  std::unique_ptr<exports::VideoEncoder> encoder_;
  std::vector<std::uint8_t> rgb_;
};

/// Renders every frame and encodes the video into `path` (atomically: a temporary file
/// renamed at the end). A cancelled export reports an error saying so.
Diagnostics writeAnimationVideo(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                                const sim::Trajectory& trajectory, const AnimationVideoOptions& options);

}  // namespace gac::editor
