#pragma once
// What the viewport's overlays and its gizmo draw and pick with this frame: the editor
// state, the view's pixel rectangle, the ImGui draw list and the mouse, and the colours
// they share.

#include <imgui.h>

#include "core/model/structure.hpp"
#include "editor/editor_state.hpp"

namespace gac::editor {

inline const ImU32 kAxisColours[3] = {IM_COL32(235, 80, 80, 255), IM_COL32(110, 210, 90, 255),
                                      IM_COL32(80, 140, 245, 255)};
inline const ImU32 kHoverColour = IM_COL32(255, 225, 90, 255);

struct ViewContext {
  EditorState& state;
  PixelRect rect;
  ImDrawList* draw = nullptr;
  double mouse_x = 0, mouse_y = 0;
  // The structure at the pose the viewport shows (the document's, or an animation's frame).
  const Structure* shown = nullptr;
  bool posed = false;  // an animation or a debug simulation is shown, not the document pose

  bool toScreen(Vec3 p, ImVec2& out) const {
    double x = 0, y = 0;
    if (!state.camera.project(rect, p, x, y)) return false;
    out = ImVec2(static_cast<float>(x), static_cast<float>(y));
    return true;
  }
  Ray mouseRay() const { return state.camera.rayThroughPixel(rect, mouse_x, mouse_y); }
  /// World length of the gizmo's handles: a constant size on screen.
  double handleLength(Vec3 at) const { return length(at - state.camera.eye()) * 0.16; }
};

}  // namespace gac::editor
