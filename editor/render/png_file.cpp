#include "editor/render/png_file.hpp"

#include <stb_image_write.h>

#include "core/io/atomic_write.hpp"

namespace gac::editor {

std::string encodePng(const std::uint8_t* rgb, int width, int height) {
  std::string png;
  auto append = [](void* target, void* data, int size) {
    static_cast<std::string*>(target)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 3, rgb, width * 3)) return {};
  return png;
}

Diagnostics writePng(const std::filesystem::path& path, const exports::RgbImage& image) {
  const std::string png = encodePng(image.pixels().data(), image.width(), image.height());
  if (png.empty()) {
    Diagnostics diagnostics;
    diagnostics.error({path.string(), 0, ""}, "cannot encode the PNG");
    return diagnostics;
  }
  return io::writeFileAtomically(path, png);
}

}  // namespace gac::editor
