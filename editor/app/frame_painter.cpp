#include "editor/app/frame_painter.hpp"

#include <epoxy/gl.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>

#include "editor/render/framebuffer.hpp"
#include "editor/render/scene_renderer.hpp"

namespace gac::editor {

namespace {

PixelBox viewportPixels(const PixelRect& rect) {
  return {static_cast<int>(rect.x), static_cast<int>(rect.y), static_cast<int>(rect.x + rect.width),
          static_cast<int>(rect.y + rect.height)};
}

/// A region (display pixels) in framebuffer pixels, rounded outwards and kept inside the framebuffer.
PixelBox framebufferPixels(const PixelBox& region, const ImVec2& scale, int width, int height) {
  return {std::max(0, static_cast<int>(region.x0 * scale.x)), std::max(0, static_cast<int>(region.y0 * scale.y)),
          std::min(width, static_cast<int>(region.x1 * scale.x + 0.999f)),
          std::min(height, static_cast<int>(region.y1 * scale.y + 0.999f))};
}

}  // namespace

FramePainter::FramePainter(bool always_whole) : always_whole_(always_whole) {}

FramePainter::~FramePainter() = default;

void FramePainter::paint(ImDrawData& draw_data, SceneInputs scene, SceneRenderer& renderer, int width, int height,
                         bool keeps_pixels) {
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  if (!kept_ || kept_->width() != width || kept_->height() != height) {
    kept_ = std::make_unique<Framebuffer>(width, height);
    changes_.invalidate();
    whole_copies_left_ = 2;
  }
  if (always_whole_) changes_.invalidate();
  const bool scene_changed = !(scene == last_scene_);
  const std::vector<PixelBox> regions = changes_.update(draw_data, scene_changed, viewportPixels(scene.viewport));
  last_scene_ = std::move(scene);

  long painted = 0;
  for (const PixelBox& box : regions) painted += static_cast<long>(box.x1 - box.x0) * (box.y1 - box.y0);
  last_share_ = static_cast<double>(painted) / std::max(1.0, static_cast<double>(draw_data.DisplaySize.x * draw_data.DisplaySize.y));

  kept_->bind();
  paintRegions(regions, draw_data, renderer, width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, kept_->id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  copied_.clear();
  if (keeps_pixels && whole_copies_left_ == 0) {
    for (const PixelBox& box : regions)
      copied_.push_back(framebufferPixels(box, draw_data.FramebufferScale, width, height));
  } else {
    copied_.push_back({0, 0, width, height});
    whole_copies_left_ = std::max(0, whole_copies_left_ - 1);
  }
  for (const PixelBox& box : copied_)
    glBlitFramebuffer(box.x0, height - box.y1, box.x1, height - box.y0, box.x0, height - box.y1, box.x1,
                      height - box.y0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

void FramePainter::paintRegions(const std::vector<PixelBox>& regions, ImDrawData& draw_data, SceneRenderer& renderer,
                                int width, int height) const {
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0.13f, 0.14f, 0.16f, 1.0f);
  for (const PixelBox& region : regions) {
    const PixelBox box = framebufferPixels(region, draw_data.FramebufferScale, width, height);
    glScissor(box.x0, height - box.y1, box.x1 - box.x0, box.y1 - box.y0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);

  const PixelBox view = viewportPixels(last_scene_.viewport);
  if (std::any_of(regions.begin(), regions.end(), [&](const PixelBox& box) { return box.overlaps(view); }))
    renderer.render(last_scene_.list, last_scene_.camera, last_scene_.viewport, height, last_scene_.pixel_scale);

  // ImGui once per region, every command cut to it, so pixels outside stay as they were.
  std::vector<ImVec4> clips;
  for (int l = 0; l < draw_data.CmdListsCount; ++l)
    for (const ImDrawCmd& command : draw_data.CmdLists[l]->CmdBuffer) clips.push_back(command.ClipRect);
  const ImVec2 origin = draw_data.DisplayPos;
  for (const PixelBox& box : regions) {
    std::size_t next = 0;
    for (int l = 0; l < draw_data.CmdListsCount; ++l)
      for (ImDrawCmd& command : draw_data.CmdLists[l]->CmdBuffer) {
        const ImVec4& clip = clips[next++];
        command.ClipRect = ImVec4(std::max(clip.x, origin.x + static_cast<float>(box.x0)),
                                  std::max(clip.y, origin.y + static_cast<float>(box.y0)),
                                  std::min(clip.z, origin.x + static_cast<float>(box.x1)),
                                  std::min(clip.w, origin.y + static_cast<float>(box.y1)));
      }
    ImGui_ImplOpenGL3_RenderDrawData(&draw_data);
  }
  std::size_t next = 0;
  for (int l = 0; l < draw_data.CmdListsCount; ++l)
    for (ImDrawCmd& command : draw_data.CmdLists[l]->CmdBuffer) command.ClipRect = clips[next++];
}

}  // namespace gac::editor
