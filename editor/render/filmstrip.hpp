#pragma once
// A filmstrip: N evenly spaced frames of an animation side by side in one PNG, each drawn
// by the viewport's renderer with the camera following the character and labelled with
// its time. Needs a current GL context.

#include <filesystem>

#include "core/export/rgb_image.hpp"
#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::editor {

struct FilmstripOptions {
  int frames = 6;          // pictures in the strip
  int frame_width = 320;   // pixels of each picture
  int frame_height = 400;
  bool ground = true;
};

/// Gap between two pictures (pixels, dark grey).
inline constexpr int kFilmstripGap = 4;

/// Which trajectory frames the strip shows: `count` evenly spaced from the first to the last.
std::vector<std::size_t> filmstripFrames(const sim::Trajectory& trajectory, int count);

/// The strip: `frames` pictures of frame_width x frame_height, kFilmstripGap apart.
Result<exports::RgbImage> renderFilmstrip(const Project& project, const sim::Model& model,
                                          const sim::Trajectory& trajectory, const FilmstripOptions& options);

/// Renders the strip and writes it to `path` as a PNG, atomically.
Diagnostics writeFilmstrip(const std::filesystem::path& path, const Project& project, const sim::Model& model,
                           const sim::Trajectory& trajectory, const FilmstripOptions& options);

}  // namespace gac::editor
