#pragma once
// Which parts of the window a frame has to repaint. With software GL (llvmpipe) every pixel is
// shaded on the cores an evolution's workers need, and most of a frame's cost was the panels'
// pixels (about 16 of 23 ms of CPU for the humanoid's Run tab at 1280x720), which barely change
// while an animation plays: a label's digits, a slider's grab, the timeline's cursor. Comparing
// this frame's ImGui draw data with the last frame's gives the rectangles whose pixels can differ;
// the 3-D view is one more rectangle, repainted whole when what it shows changes.

#include <imgui.h>

#include <vector>

namespace gac::editor {

/// A rectangle in whole framebuffer pixels, origin top-left, [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool overlaps(const PixelBox& other) const {
    return x0 < other.x1 && other.x0 < x1 && y0 < other.y1 && other.y0 < y1;
  }
  friend bool operator==(const PixelBox&, const PixelBox&) = default;
};

class ChangedRegions {
 public:
  /// The disjoint rectangles to repaint, given this frame's draw data: where it differs from the
  /// last frame's, and the whole `viewport` (the 3-D view) if `scene_changed` or if any of those
  /// touches it. Everything on the first frame, after a change of display size or scale, and
  /// after `invalidate()`. Draw data in a framebuffer scale other than 1 repaints everything.
  std::vector<PixelBox> update(const ImDrawData& draw_data, bool scene_changed, const PixelBox& viewport);
  /// The next update repaints everything (the kept pixels are gone).
  void invalidate() { valid_ = false; }

 private:
  struct ListCopy {
    std::vector<ImDrawVert> vertices;
    std::vector<ImDrawIdx> indices;
    std::vector<ImDrawCmd> commands;
  };
  std::vector<ListCopy> previous_;
  ImVec2 display_size_{0.0f, 0.0f};
  bool valid_ = false;
};

/// `regions` made disjoint: overlapping rectangles replaced by their bounding box, until none overlap.
std::vector<PixelBox> disjointRegions(const std::vector<PixelBox>& regions);

}  // namespace gac::editor
