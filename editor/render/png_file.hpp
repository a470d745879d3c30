#pragma once
// PNG files of RGB pictures (stb_image_write, from Debian's libstb), written atomically.

#include <filesystem>
#include <string>

#include "core/export/rgb_image.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::editor {

/// The PNG bytes of `width` x `height` RGB pixels (top row first); empty if encoding fails.
std::string encodePng(const std::uint8_t* rgb, int width, int height);
/// Writes `image` as a PNG to `path` atomically.
Diagnostics writePng(const std::filesystem::path& path, const exports::RgbImage& image);

}  // namespace gac::editor
