#pragma once
// Paints each frame into pixels kept from the last one (an offscreen framebuffer) and copies
// them to the window: only the regions that changed (gui/changed_regions.hpp) are cleared and
// drawn again, the 3-D view whole when what it shows changed. A window's back buffer keeps
// nothing between frames, hence the framebuffer. --full-redraw paints every frame whole.

#include <imgui.h>

#include <memory>
#include <vector>

#include "editor/gui/changed_regions.hpp"
#include "editor/render/render_list.hpp"
#include "editor/viewport/camera.hpp"

namespace gac::editor {

class Framebuffer;
class SceneRenderer;

/// Everything the 3-D view's pixels depend on.
struct SceneInputs {
  RenderList list;
  OrbitCamera camera;
  PixelRect viewport;
  double pixel_scale = 1.0;
  friend bool operator==(const SceneInputs&, const SceneInputs&) = default;
};

class FramePainter {
 public:
  explicit FramePainter(bool always_whole);
  FramePainter(const FramePainter&) = delete;
  FramePainter& operator=(const FramePainter&) = delete;
  ~FramePainter();

  /// Paints `draw_data` over `scene` into the kept pixels (`width` x `height` framebuffer pixels),
  /// then copies them into the framebuffer bound for drawing, which is left bound for reading too:
  /// the pixels that changed if it `keeps_pixels` (Platform::keepsPixels), else all of them.
  /// The commands' clip rectangles are changed while painting and restored.
  void paint(ImDrawData& draw_data, SceneInputs scene, SceneRenderer& renderer, int width, int height,
             bool keeps_pixels);
  /// The framebuffer pixels (origin top-left) the last paint copied into the bound framebuffer.
  const std::vector<PixelBox>& lastCopied() const { return copied_; }
  /// The share of the window's pixels the last paint repainted (1: all of them).
  double lastRepaintedShare() const { return last_share_; }

 private:
  void paintRegions(const std::vector<PixelBox>& regions, ImDrawData& draw_data, SceneRenderer& renderer, int width,
                    int height) const;

  bool always_whole_;
  std::unique_ptr<Framebuffer> kept_;
  ChangedRegions changes_;
  SceneInputs last_scene_;
  double last_share_ = 1.0;
  std::vector<PixelBox> copied_;
  // Frames still copied whole after a change of size: the window system may give the window's
  // framebuffer its new size a frame after the window reports it.
  int whole_copies_left_ = 0;
};

}  // namespace gac::editor
