#pragma once
// An offscreen framebuffer (RGBA8 colour, 24-bit depth + stencil) in the current GL
// context: what headless frames and exported video frames are drawn into.

#include <epoxy/gl.h>

#include <cstdint>
#include <vector>

namespace gac::editor {

class Framebuffer {
 public:
  /// Allocates `width` x `height` pixels in the current context.
  Framebuffer(int width, int height);
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  ~Framebuffer();

  /// False if the driver refused the attachments.
  bool complete() const;
  void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }
  GLuint id() const { return framebuffer_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixels as RGB, top row first (GL stores the bottom row first).
  void readRgb(std::vector<std::uint8_t>& rgb) const;

 private:
  int width_, height_;
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace gac::editor
