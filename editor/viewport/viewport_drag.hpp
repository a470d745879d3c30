#pragma once
// The mouse drag going on in the viewport, if any, with what it started from.

#include <string>

#include "core/model/structure.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

enum class ViewportDragKind {
  None,
  Pending,        // pressed, not moved far enough to be a drag yet (a click if released now)
  Orbit,
  Pan,
  GizmoMove,      // a body along an axis
  GizmoRotate,    // a body about an axis
  GizmoResize,    // a body's half-extents / radius
  TargetMove,     // a pose target (ghost) in the view plane, or along a gizmo axis
  ToleranceResize,
};

struct ViewportDrag {
  ViewportDragKind kind = ViewportDragKind::None;
  int axis = 0;                 // gizmo axis 0..2
  double start_mouse_x = 0, start_mouse_y = 0;
  double start_parameter = 0;   // where along the axis the drag started (units)
  Vec3 start_direction;         // rotate: start vector in the rotation plane
  Vec3 start_point;             // view-plane drags: where the ray first met the plane
  Vec3 start_position;          // the dragged thing's position at the start
  Vec3 start_size;              // half-extents, radius (x) or tolerance at the start
  AngleAxis start_orientation;
  std::size_t body = 0;         // body being dragged (gizmo drags)
  std::string target_body;      // pose target being dragged ("" = COM)
  bool target_on_axis = false;  // TargetMove along gizmo axis `axis` rather than the view plane
  bool pressed_on_body = false; // Pending: the press hit a body or ghost (target drag in pose mode)
  bool hinge_anchor = false;    // GizmoMove drags hinge `body`'s anchor, not a body
};

}  // namespace gac::editor
