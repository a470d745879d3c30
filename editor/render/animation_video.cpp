#include "editor/render/animation_video.hpp"

#include "core/export/animation_recording.hpp"

namespace gac::editor {

Result<std::unique_ptr<AnimationVideoWriter>> AnimationVideoWriter::start(const std::filesystem::path& path,
                                                                          const Project& project,
                                                                          const sim::Model& model,
                                                                          const sim::Trajectory& trajectory,
                                                                          const AnimationVideoOptions& options) {
  using Started = Result<std::unique_ptr<AnimationVideoWriter>>;
  Diagnostics diagnostics;
  const SourceRef where{path.string(), 0, ""};
  exports::VideoSettings settings = options.video;
  settings.fps = trajectory.rate;
  std::unique_ptr<AnimationVideoWriter> writer(new AnimationVideoWriter(project, trajectory));
  writer->frames_ = exports::evenlySpacedFrames(trajectory);
  if (writer->frames_.empty()) {
    diagnostics.error(where, "the animation has no frame to show");
    return Started::failure(diagnostics);
  }
  if (std::string problem = exports::checkVideoSettings(settings); !problem.empty()) {
    diagnostics.error(where, problem);
    return Started::failure(diagnostics);
  }
  std::string error;
  if (!writer->renderer_.initialise(settings.width, settings.height, error)) {
    diagnostics.error(where, error);
    return Started::failure(diagnostics);
  }
  auto encoder = exports::VideoEncoder::start(path, settings);
  if (!encoder) return Started::failure(encoder.diagnostics());
  writer->encoder_ = std::move(encoder).value();
  writer->camera_ = planFollowCamera(project.view, model, trajectory, static_cast<double>(settings.width) / settings.height);
  writer->ground_ = options.ground && project.scene.has_ground;
  if (settings.format == exports::VideoFormat::Gif) {
    // The GIF's one palette comes from a few frames spread over the clip.
    std::vector<std::vector<std::uint8_t>> samples;
    constexpr std::size_t kPaletteFrames = 8;
    const std::vector<std::size_t>& frames = writer->frames_;
    for (std::size_t i = 0; i < kPaletteFrames; ++i) {
      const sim::SimFrame& frame = trajectory.frames[frames[i * (frames.size() - 1) / (kPaletteFrames - 1)]];
      writer->renderer_.render(project.structure, frame, writer->ground_, writer->camera_.at(frame), writer->rgb_);
      samples.push_back(writer->rgb_);
    }
    Diagnostics palette = writer->encoder_->makePalette(samples);
    if (palette.hasErrors()) {
      writer->encoder_->cancel();
      return Started::failure(palette);
    }
  }
  return Started(std::move(writer));
}

bool AnimationVideoWriter::writeNextFrame() {
  if (allFramesWritten()) return false;
  const sim::SimFrame& frame = trajectory_.frames[frames_[next_]];
  renderer_.render(project_.structure, frame, ground_, camera_.at(frame), rgb_);
  ++next_;
  return encoder_->writeFrame(rgb_.data());
}

Diagnostics writeAnimationVideo(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                                const sim::Trajectory& trajectory, const AnimationVideoOptions& options) {
  auto started = AnimationVideoWriter::start(path, project, model, trajectory, options);
  if (!started) return started.diagnostics();
  AnimationVideoWriter& writer = *started.value();
  while (!writer.allFramesWritten()) {
    if (!writer.writeNextFrame()) break;  // ffmpeg stopped: finish() says why
    if (options.progress && !options.progress(writer.framesDone(), writer.framesTotal())) {
      writer.cancel();
      Diagnostics diagnostics;
      diagnostics.error({path.string(), 0, ""}, "cancelled; the file was not written");
      return diagnostics;
    }
  }
  return writer.finish();
}

}  // namespace gac::editor
