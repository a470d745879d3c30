#pragma once
// An OpenGL 3.3 core context without any window or display: EGL on Mesa's surfaceless
// platform (EGL_MESA_platform_surfaceless). Frames go into a Framebuffer. Used by the
// editor's --headless mode and by `gac export` for video and filmstrips.

#include <epoxy/egl.h>

#include <memory>
#include <string>

namespace gac::editor {

class EglContext {
 public:
  /// Creates the context and makes it current on this thread; nothing (and `error` says
  /// why) if EGL cannot provide one.
  static std::unique_ptr<EglContext> create(std::string& error);
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  /// Releases and destroys the context (free every GL object before).
  ~EglContext();

 private:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  EGLDisplay display_;
  EGLContext context_;
};

}  // namespace gac::editor
