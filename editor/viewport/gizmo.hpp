#pragma once
// The viewport's move / rotate / resize gizmo: what it acts on (a body, a hinge's anchor, a
// pose target), its handles drawn and picked, and the drags that edit the document through
// it, including dragging a pose target's ghost. The math is in gizmo_math.hpp.

#include <string>

#include "editor/viewport/gizmo_math.hpp"
#include "editor/viewport/viewport_context.hpp"

namespace gac::editor {

/// What the gizmo acts on this frame, and its handles' frame.
struct GizmoTarget {
  enum class Kind { None, Body, HingeAnchor, PoseTarget } kind = Kind::None;
  Vec3 origin;
  Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  GizmoMode mode = GizmoMode::Move;
  std::size_t index = 0;   // body or hinge
  std::string target_body; // pose target
};

/// The gizmo of the selection, drawn on `shown` (the structure at the pose the viewport shows).
GizmoTarget currentGizmoTarget(EditorState& state, const Structure& shown);
/// The gizmo handle under the mouse, or -1.
int hoveredGizmoHandle(const ViewContext& view, const GizmoTarget& gizmo);
/// Draws the handles (`hovered` and `dragging` axes highlighted, -1 for none) and records
/// where they are in state.gizmo_screen.
void drawGizmo(const ViewContext& view, const GizmoTarget& gizmo, int hovered, int dragging);
/// Starts dragging handle `axis` of `gizmo` where the mouse is.
void beginGizmoDrag(ViewContext& view, const GizmoTarget& gizmo, int axis);
/// One frame of the drag going on: moves, rotates or resizes the body, moves the hinge
/// anchor, moves the pose target (along an axis or in the view plane) or resizes its
/// tolerance box; snaps when the snap setting (inverted by Ctrl) says so.
void continueGizmoDrag(ViewContext& view, const GizmoTarget& gizmo);

}  // namespace gac::editor
