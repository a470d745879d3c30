#include "editor/render/animation_video.hpp"

#include "core/export/animation_recording.hpp"
#include "editor/render/animation_frame_renderer.hpp"
#include "editor/render/follow_camera.hpp"

namespace gac::editor {

Diagnostics writeAnimationVideo(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                                const sim::Trajectory& trajectory, const AnimationVideoOptions& options) {
  Diagnostics diagnostics;
  const SourceRef where{path.string(), 0, ""};
  exports::VideoSettings settings = options.video;
  settings.fps = trajectory.rate;
  const std::vector<std::size_t> frames = exports::evenlySpacedFrames(trajectory);
  if (frames.empty()) {
    diagnostics.error(where, "the animation has no frame to show");
    return diagnostics;
  }
  if (std::string problem = exports::checkVideoSettings(settings); !problem.empty()) {
    diagnostics.error(where, problem);
    return diagnostics;
  }
  AnimationFrameRenderer renderer;
  std::string error;
  if (!renderer.initialise(settings.width, settings.height, error)) {
    diagnostics.error(where, error);
    return diagnostics;
  }
  auto encoder = exports::VideoEncoder::start(path, settings);
  if (!encoder) return encoder.diagnostics();
  const FollowCamera camera =
      planFollowCamera(project.view, model, trajectory, static_cast<double>(settings.width) / settings.height);
  const bool ground = options.ground && project.scene.has_ground;
  std::vector<std::uint8_t> rgb;
  if (settings.format == exports::VideoFormat::Gif) {
    // The GIF's one palette comes from a few frames spread over the clip.
    std::vector<std::vector<std::uint8_t>> samples;
    constexpr std::size_t kPaletteFrames = 8;
    for (std::size_t i = 0; i < kPaletteFrames; ++i) {
      const sim::SimFrame& frame = trajectory.frames[frames[i * (frames.size() - 1) / (kPaletteFrames - 1)]];
      renderer.render(project.structure, frame, ground, camera.at(frame), rgb);
      samples.push_back(rgb);
    }
    Diagnostics palette = encoder.value()->makePalette(samples);
    if (palette.hasErrors()) return palette;
  }
  const int total = static_cast<int>(frames.size());
  for (int done = 0; done < total; ++done) {
    const sim::SimFrame& frame = trajectory.frames[frames[static_cast<std::size_t>(done)]];
    renderer.render(project.structure, frame, ground, camera.at(frame), rgb);
    if (!encoder.value()->writeFrame(rgb.data())) break;  // ffmpeg stopped: finish() says why
    if (options.progress && !options.progress(done + 1, total)) {
      encoder.value()->cancel();
      diagnostics.error(where, "cancelled; the file was not written");
      return diagnostics;
    }
  }
  return encoder.value()->finish();
}

}  // namespace gac::editor
