#include "editor/render/filmstrip.hpp"

#include <cmath>
#include <cstdio>

#include "core/export/animation_recording.hpp"
#include "core/export/rgb_image.hpp"
#include "editor/render/animation_frame_renderer.hpp"
#include "editor/render/follow_camera.hpp"
#include "editor/render/png_file.hpp"

namespace gac::editor {

std::vector<std::size_t> filmstripFrames(const sim::Trajectory& trajectory, int count) {
  std::vector<std::size_t> frames;
  const std::size_t total = trajectory.frames.size();
  if (total == 0 || count < 1) return frames;
  for (int i = 0; i < count; ++i) {
    const double at = count == 1 ? 0.0 : static_cast<double>(i) * static_cast<double>(total - 1) / (count - 1);
    frames.push_back(static_cast<std::size_t>(std::lround(at)));
  }
  return frames;
}

Result<exports::RgbImage> renderFilmstrip(const Project& project, const sim::Model& model,
                                          const sim::Trajectory& trajectory, const FilmstripOptions& options) {
  using StripResult = Result<exports::RgbImage>;
  Diagnostics diagnostics;
  const SourceRef where{"filmstrip", 0, ""};
  if (options.frames < 1 || options.frames > 64) {
    diagnostics.error(where, "a filmstrip holds 1 to 64 frames, asked for " + std::to_string(options.frames));
    return StripResult::failure(diagnostics);
  }
  if (static_cast<std::size_t>(options.frames) > trajectory.frames.size()) {
    diagnostics.error(where, "the animation has only " + std::to_string(trajectory.frames.size()) + " frames, asked for " +
                                 std::to_string(options.frames));
    return StripResult::failure(diagnostics);
  }
  AnimationFrameRenderer renderer;
  std::string error;
  if (!renderer.initialise(options.frame_width, options.frame_height, error)) {
    diagnostics.error(where, error);
    return StripResult::failure(diagnostics);
  }
  const FollowCamera camera = planFollowCamera(project.view, model, trajectory,
                                               static_cast<double>(options.frame_width) / options.frame_height);
  const int width = options.frames * options.frame_width + (options.frames - 1) * kFilmstripGap;
  exports::RgbImage strip(width, options.frame_height, exports::Rgb{40, 40, 44});
  std::vector<std::uint8_t> rgb;
  const bool ground = options.ground && project.scene.has_ground;
  int x = 0;
  for (std::size_t f : filmstripFrames(trajectory, options.frames)) {
    const sim::SimFrame& frame = trajectory.frames[f];
    renderer.render(project.structure, frame, ground, camera.at(frame), rgb);
    exports::RgbImage picture(options.frame_width, options.frame_height);
    picture.pixels() = rgb;
    char label[32];
    std::snprintf(label, sizeof label, "t = %.2f s", frame.time);
    picture.drawText(9, 9, label, exports::Rgb{20, 20, 20}, 2);  // a shadow under the white label
    picture.drawText(8, 8, label, exports::Rgb{255, 255, 255}, 2);
    strip.paste(picture, x, 0);
    x += options.frame_width + kFilmstripGap;
  }
  return StripResult(std::move(strip));
}

Diagnostics writeFilmstrip(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                           const sim::Trajectory& trajectory, const FilmstripOptions& options) {
  auto strip = renderFilmstrip(project, model, trajectory, options);
  if (!strip) {
    Diagnostics diagnostics;
    for (Diagnostic item : strip.diagnostics().items()) {
      item.where.file = path.string();
      diagnostics.add(item);
    }
    return diagnostics;
  }
  return writePng(path, strip.value());
}

}  // namespace gac::editor
