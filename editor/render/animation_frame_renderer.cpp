#include "editor/render/animation_frame_renderer.hpp"

#include "editor/render/body_instances.hpp"

namespace gac::editor {

bool AnimationFrameRenderer::initialise(int width, int height, std::string& error) {
  if (!renderer_.initialise(error)) return false;
  framebuffer_ = std::make_unique<Framebuffer>(width, height);
  if (!framebuffer_->complete()) {
    error = "the offscreen framebuffer of " + std::to_string(width) + "x" + std::to_string(height) + " is incomplete";
    framebuffer_.reset();
    return false;
  }
  return true;
}

void AnimationFrameRenderer::render(const Structure& structure, const sim::SimFrame& frame, bool show_ground,
                                    const OrbitCamera& camera, std::vector<std::uint8_t>& rgb) {
  framebuffer_->bind();
  const PixelRect viewport{0.0, 0.0, static_cast<double>(width()), static_cast<double>(height())};
  renderer_.render(animationFrameRenderList(structure, frame, show_ground), camera, viewport, height(), 1.0);
  glFinish();
  framebuffer_->readRgb(rgb);
}

}  // namespace gac::editor
