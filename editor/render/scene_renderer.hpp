#pragma once
// Draws a RenderList into whatever framebuffer is bound (the window's, or an FBO when
// headless): a sky gradient, the ground with grid and soft contact shadows, lit shapes,
// selection outlines, then translucent shapes.

#include <memory>
#include <string>

#include "editor/render/meshes.hpp"
#include "editor/render/render_list.hpp"
#include "editor/render/shader_program.hpp"
#include "editor/viewport/camera.hpp"

namespace gac::editor {

class SceneRenderer {
 public:
  /// Compiles shaders and uploads meshes; false (with `error`) if the GL driver refuses.
  bool initialise(std::string& error);
  /// Draws `list` seen by `camera` into pixel rectangle `viewport` of a framebuffer
  /// `framebuffer_height` pixels tall (window pixels times `pixel_scale`).
  void render(const RenderList& list, const OrbitCamera& camera, const PixelRect& viewport, int framebuffer_height,
              double pixel_scale);

 private:
  void drawInstance(const MeshInstance& instance, const Mat4& view_projection, bool as_outline, double outline_width);

  ShaderProgram mesh_program_;
  ShaderProgram ground_program_;
  ShaderProgram sky_program_;
  GpuMesh cube_;
  GpuMesh sphere_;
  GpuMesh ground_quad_;
  GLuint empty_vao_ = 0;  // the sky's full-screen triangle needs a bound VAO in core profile
};

}  // namespace gac::editor
