#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "editor/app/platform.hpp"
#include "editor/render/egl_context.hpp"
#include "editor/render/framebuffer.hpp"

#include <chrono>
#include <memory>
#include <thread>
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
  HeadlessPlatform(std::unique_ptr<EglContext> context, int width, int height)
      : context_(std::move(context)), framebuffer_(std::make_unique<Framebuffer>(width, height)) {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "gac_headless";
    mapKeysLikeGlfw(io);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~HeadlessPlatform() override {
    ImGui_ImplOpenGL3_Shutdown();
    framebuffer_.reset();  // GL objects go before their context
  }
  bool complete() const { return framebuffer_->complete(); }
  void pollEvents() override {}
  // No input arrives offscreen: the wait is the whole timeout.
  void waitEvents(double timeout_seconds) override {
    std::this_thread::sleep_for(std::chrono::duration<double>(timeout_seconds));
  }
  void newFrame(double delta_seconds) override {
    ImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(framebuffer_->width()), static_cast<float>(framebuffer_->height()));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = static_cast<float>(delta_seconds);
  }
  void bindFramebuffer() override { framebuffer_->bind(); }
  int framebufferWidth() const override { return framebuffer_->width(); }
  int framebufferHeight() const override { return framebuffer_->height(); }
  double pixelScale() const override { return 1.0; }
  bool keepsPixels() const override { return true; }  // an offscreen framebuffer
  void present(const std::vector<PixelBox>&) override { glFinish(); }
  bool closeRequested() const override { return close_requested_; }
  void cancelClose() override { close_requested_ = false; }
  void setTitle(const std::string&) override {}
  std::vector<std::string> takeDroppedFiles() override { return std::exchange(dropped_, {}); }
  void dropFiles(std::vector<std::string> paths) override {
    dropped_.insert(dropped_.end(), paths.begin(), paths.end());
  }
  void requestClose() override { close_requested_ = true; }
  std::optional<PixelRect> windowRect() const override { return std::nullopt; }
  void placeWindow(const PixelRect&) override {}

 private:
  std::unique_ptr<EglContext> context_;
  std::unique_ptr<Framebuffer> framebuffer_;
  std::vector<std::string> dropped_;  // by a script's `drop`
  bool close_requested_ = false;      // by a script's `close`
};

}  // namespace

std::unique_ptr<Platform> createHeadlessPlatform(int width, int height, std::string& error) {
  auto context = EglContext::create(error);
  if (!context) return nullptr;
  auto platform = std::make_unique<HeadlessPlatform>(std::move(context), width, height);
  if (!platform->complete()) {
    error = "headless rendering: the offscreen framebuffer is incomplete";
    return nullptr;
  }
  return platform;
}

}  // namespace gac::editor
