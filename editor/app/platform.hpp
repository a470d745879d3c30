#pragma once
// Where frames go: a GLFW window (X11 via GLX) or, with --headless, an EGL surfaceless
// context rendering into an offscreen framebuffer. Both set up the ImGui backends.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/gui/changed_regions.hpp"
#include "editor/viewport/camera.hpp"

namespace gac::editor {

class Platform {
 public:
  virtual ~Platform() = default;
  /// Processes window events (input, resize, drops, close button).
  virtual void pollEvents() = 0;
  /// Waits up to `timeout_seconds` for an event (idle frames need not spin).
  virtual void waitEvents(double timeout_seconds) = 0;
  /// Starts an ImGui frame for the platform (display size, time, input), before ImGui::NewFrame.
  virtual void newFrame(double delta_seconds) = 0;
  /// Binds the framebuffer frames are drawn into.
  virtual void bindFramebuffer() = 0;
  virtual int framebufferWidth() const = 0;
  virtual int framebufferHeight() const = 0;
  /// Window pixels to framebuffer pixels.
  virtual double pixelScale() const = 0;
  /// Whether the framebuffer keeps its pixels from one frame to the next, so that a frame
  /// copies into it only the pixels that changed (the full-window copy was most of a still
  /// frame's CPU with software GL) and present() shows only those.
  virtual bool keepsPixels() const = 0;
  /// Shows the frame (swap buffers; nothing when headless). With keepsPixels(), `changed` holds
  /// the framebuffer pixels (origin top-left) that differ from the frame shown before.
  virtual void present(const std::vector<PixelBox>& changed) = 0;
  /// The user closed the window; `cancelClose` keeps it open (unsaved-changes prompt).
  virtual bool closeRequested() const = 0;
  virtual void cancelClose() = 0;
  virtual void setTitle(const std::string& title) = 0;
  /// Files dropped onto the window since the last call.
  virtual std::vector<std::string> takeDroppedFiles() = 0;
  /// Queues `paths` as if dropped onto the window (GLFW's drop callback, a script's `drop`).
  virtual void dropFiles(std::vector<std::string> paths) = 0;
  /// Acts as the window's close button (a script's `close`).
  virtual void requestClose() = 0;
  /// Where the window is on the screen (screen pixels, its client area); nothing headless.
  virtual std::optional<PixelRect> windowRect() const = 0;
  /// Moves and sizes the window to `rect`, onto a visible screen if `rect` is on none.
  virtual void placeWindow(const PixelRect& rect) = 0;
};

/// A window of `width` x `height`; nothing (and `error` says why) if there is no display.
std::unique_ptr<Platform> createWindowPlatform(int width, int height, const std::string& title, std::string& error);
/// An offscreen EGL surfaceless context; nothing (with `error`) if EGL cannot provide one.
std::unique_ptr<Platform> createHeadlessPlatform(int width, int height, std::string& error);

}  // namespace gac::editor
