#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "editor/app/platform.hpp"

#include <utility>

namespace gac::editor {

namespace {

/// The keys ImGui's navigation and text fields use, mapped to GLFW codes as the GLFW
/// backend does, so that scripted key presses mean the same with and without a window.
void mapKeysLikeGlfw(ImGuiIO& io) {
  const std::pair<ImGuiKey_, int> keys[] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},         {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},   {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
      {ImGuiKey_UpArrow, GLFW_KEY_UP},      {ImGuiKey_DownArrow, GLFW_KEY_DOWN},   {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},     {ImGuiKey_End, GLFW_KEY_END},
      {ImGuiKey_Insert, GLFW_KEY_INSERT},   {ImGuiKey_Delete, GLFW_KEY_DELETE},    {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},     {ImGuiKey_Enter, GLFW_KEY_ENTER},      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
      {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A},         {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},             {ImGuiKey_X, GLFW_KEY_X},              {ImGuiKey_Y, GLFW_KEY_Y},
      {ImGuiKey_Z, GLFW_KEY_Z},
  };
  for (auto [imgui_key, glfw_key] : keys) io.KeyMap[imgui_key] = glfw_key;
}

class HeadlessPlatform final : public Platform {
 public:
  HeadlessPlatform(EGLDisplay display, EGLContext context, int width, int height)
      : display_(display), context_(context), width_(width), height_(height) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "gac_headless";
    mapKeysLikeGlfw(io);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~HeadlessPlatform() override {
    ImGui_ImplOpenGL3_Shutdown();
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteFramebuffers(1, &framebuffer_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  bool complete() const { return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }
  void pollEvents() override {}
  void waitEvents(double) override {}
  void newFrame(double delta_seconds) override {
    ImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = static_cast<float>(delta_seconds);
  }
  void bindFramebuffer() override { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }
  int framebufferWidth() const override { return width_; }
  int framebufferHeight() const override { return height_; }
  double pixelScale() const override { return 1.0; }
  void present() override { glFinish(); }
  bool closeRequested() const override { return close_requested_; }
  void cancelClose() override { close_requested_ = false; }
  void setTitle(const std::string&) override {}
  std::vector<std::string> takeDroppedFiles() override { return std::exchange(dropped_, {}); }
  void dropFiles(std::vector<std::string> paths) override {
    dropped_.insert(dropped_.end(), paths.begin(), paths.end());
  }
  void requestClose() override { close_requested_ = true; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  int width_, height_;
  std::vector<std::string> dropped_;  // by a script's `drop`
  bool close_requested_ = false;      // by a script's `close`
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace

std::unique_ptr<Platform> createHeadlessPlatform(int width, int height, std::string& error) {
  EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) {
    error = "headless rendering: no EGL surfaceless display (Mesa's EGL_MESA_platform_surfaceless)";
    return nullptr;
  }
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1 ||
      !eglBindAPI(EGL_OPENGL_API)) {
    error = "headless rendering: no EGL configuration for desktop OpenGL";
    eglTerminate(display);
    return nullptr;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    error = "headless rendering: cannot create an OpenGL 3.3 core context";
    eglTerminate(display);
    return nullptr;
  }
  auto platform = std::make_unique<HeadlessPlatform>(display, context, width, height);
  if (!platform->complete()) {
    error = "headless rendering: the offscreen framebuffer is incomplete";
    return nullptr;
  }
  return platform;
}

}  // namespace gac::editor
