#include "editor/render/screenshot.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <vector>

#include "core/io/atomic_write.hpp"
#include "editor/render/png_file.hpp"

namespace gac::editor {

bool saveFramebufferPng(const std::string& path, int width, int height, std::string& error) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one; PNG's is the top one.
  std::vector<unsigned char> flipped(pixels.size());
  std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
  for (int row = 0; row < height; ++row)
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<std::size_t>(height - 1 - row)),
                row_bytes, flipped.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<std::size_t>(row)));
  // Encode in memory, then write through core's atomic write (temp file + rename).
  const std::string png = encodePng(flipped.data(), width, height);
  if (png.empty()) {
    error = "cannot encode screenshot " + path;
    return false;
  }
  Diagnostics problems = io::writeFileAtomically(path, png);
  if (problems.hasErrors()) {
    error = problems.toString();
    return false;
  }
  return true;
}

}  // namespace gac::editor
