#pragma once
// Saving what was drawn: reads the bound framebuffer and writes a PNG atomically.

#include <string>

namespace gac::editor {

/// Reads `width` x `height` pixels of the current read framebuffer (bottom-up, as GL
/// stores them), flips them top-down and writes an RGB PNG. False with `error` on failure.
bool saveFramebufferPng(const std::string& path, int width, int height, std::string& error);

}  // namespace gac::editor
