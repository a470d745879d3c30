#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "editor/app/platform.hpp"
#include "editor/app/window_placement.hpp"

#include <cstring>
#include <utility>

// Last: Xlib's macros (None, Bool, Status...) must not meet the headers above.
#include <epoxy/glx.h>

// GLFW's native access (glfw3native.h, whose X11 part needs the Xrandr headers): the X display,
// and the window's GLX drawable (None unless its context is GLX's, not EGL's).
extern "C" Display* glfwGetX11Display(void);
extern "C" GLXWindow glfwGetGLXWindow(GLFWwindow* window);

namespace gac::editor {

namespace {

/// GLFW's description of its last error.
std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown error";
}

/// With software GL (llvmpipe, softpipe) every pixel a frame copies costs CPU on the cores an
/// evolution needs: a still frame's full-window copy from the kept pixels was about 5 ms at
/// 1280x720. GLX_MESA_copy_sub_buffer shows just the changed pixels, and as the buffers are
/// never swapped the back buffer keeps the rest. Hardware GL keeps swapping (vsync, no tearing).
struct SubBufferPresenter {
  Display* display = nullptr;
  GLXDrawable drawable = 0;
};

std::optional<SubBufferPresenter> subBufferPresenter(GLFWwindow* window) {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!renderer || (!std::strstr(renderer, "llvmpipe") && !std::strstr(renderer, "softpipe"))) return std::nullopt;
  SubBufferPresenter presenter{glfwGetX11Display(), glfwGetGLXWindow(window)};
  if (!presenter.display || !presenter.drawable || !epoxy_has_glx(presenter.display) ||
      !epoxy_has_glx_extension(presenter.display, DefaultScreen(presenter.display), "GLX_MESA_copy_sub_buffer"))
    return std::nullopt;
  return presenter;
}

class WindowPlatform final : public Platform {
 public:
  explicit WindowPlatform(GLFWwindow* window) : window_(window), sub_buffer_(subBufferPresenter(window)) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
      static_cast<WindowPlatform*>(glfwGetWindowUserPointer(w))->dropFiles({paths, paths + count});
    });
    // The window system lost (part of) what the window showed: show the whole frame again.
    glfwSetWindowRefreshCallback(
        window_, [](GLFWwindow* w) { static_cast<WindowPlatform*>(glfwGetWindowUserPointer(w))->show_whole_ = true; });
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~WindowPlatform() override {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  void pollEvents() override { glfwPollEvents(); }
  void waitEvents(double timeout_seconds) override { glfwWaitEventsTimeout(timeout_seconds); }
  void newFrame(double) override {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
  }
  void bindFramebuffer() override { glBindFramebuffer(GL_FRAMEBUFFER, 0); }
  int framebufferWidth() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
  }
  int framebufferHeight() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
  }
  double pixelScale() const override {
    int fw = 0, fh = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glfwGetWindowSize(window_, &ww, &wh);
    return ww > 0 ? static_cast<double>(fw) / ww : 1.0;
  }
  bool keepsPixels() const override { return sub_buffer_.has_value(); }
  void present(const std::vector<PixelBox>& changed) override {
    if (!sub_buffer_) {
      glfwSwapBuffers(window_);
      return;
    }
    const int height = framebufferHeight();
    auto show = [&](const PixelBox& box) {
      glXCopySubBufferMESA(sub_buffer_->display, sub_buffer_->drawable, box.x0, height - box.y1, box.x1 - box.x0,
                           box.y1 - box.y0);
    };
    if (std::exchange(show_whole_, false)) show({0, 0, framebufferWidth(), height});
    else
      for (const PixelBox& box : changed) show(box);
  }
  bool closeRequested() const override { return glfwWindowShouldClose(window_); }
  void cancelClose() override { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
  void setTitle(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
  std::vector<std::string> takeDroppedFiles() override { return std::exchange(dropped_, {}); }
  void dropFiles(std::vector<std::string> paths) override {
    dropped_.insert(dropped_.end(), paths.begin(), paths.end());
  }
  void requestClose() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
  std::optional<PixelRect> windowRect() const override {
    int x = 0, y = 0, width = 0, height = 0;
    glfwGetWindowPos(window_, &x, &y);
    glfwGetWindowSize(window_, &width, &height);
    return PixelRect{static_cast<double>(x), static_cast<double>(y), static_cast<double>(width), static_cast<double>(height)};
  }
  void placeWindow(const PixelRect& rect) override {
    std::vector<PixelRect> screens;
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    for (int i = 0; i < count; ++i) {
      int x = 0, y = 0, width = 0, height = 0;
      glfwGetMonitorWorkarea(monitors[i], &x, &y, &width, &height);
      if (width > 0 && height > 0)
        screens.push_back({static_cast<double>(x), static_cast<double>(y), static_cast<double>(width), static_cast<double>(height)});
    }
    const PixelRect placed = visibleWindowRect(rect, screens);
    glfwSetWindowSize(window_, static_cast<int>(placed.width), static_cast<int>(placed.height));
    glfwSetWindowPos(window_, static_cast<int>(placed.x), static_cast<int>(placed.y));
  }

 private:
  GLFWwindow* window_;
  std::optional<SubBufferPresenter> sub_buffer_;
  bool show_whole_ = true;  // the first frame, and after the window system lost its pixels
  std::vector<std::string> dropped_;
};

}  // namespace

std::unique_ptr<Platform> createWindowPlatform(int width, int height, const std::string& title, std::string& error) {
  if (!glfwInit()) {
    error = "cannot open a window: " + lastGlfwError();
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    error = "cannot create an OpenGL 3.3 core window: " + lastGlfwError();
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return std::make_unique<WindowPlatform>(window);
}

}  // namespace gac::editor
