#pragma once
// Draws frames of a recorded animation offscreen with the viewport's SceneRenderer (the
// same shading, contact shadows and ground grid) and reads them back as RGB pixels.
// Needs a current GL context: EglContext for `gac export`, the editor's own in the editor.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/sim_frame.hpp"
#include "editor/render/framebuffer.hpp"
#include "editor/render/scene_renderer.hpp"
#include "editor/viewport/camera.hpp"

namespace gac::editor {

class AnimationFrameRenderer {
 public:
  /// Builds the renderer and a `width` x `height` framebuffer; false with `error` on failure.
  bool initialise(int width, int height, std::string& error);
  /// Draws `frame` of `structure`'s animation seen by `camera`; `rgb` gets width x height
  /// x 3 bytes, top row first.
  void render(const Structure& structure, const sim::SimFrame& frame, bool show_ground, const OrbitCamera& camera,
              std::vector<std::uint8_t>& rgb);
  int width() const { return framebuffer_ ? framebuffer_->width() : 0; }
  int height() const { return framebuffer_ ? framebuffer_->height() : 0; }

 private:
  std::unique_ptr<Framebuffer> framebuffer_;
  SceneRenderer renderer_;
};

}  // namespace gac::editor
