#include "editor/viewport/gizmo.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "editor/edit/pose_targets.hpp"
#include "editor/edit/structure_edits.hpp"

namespace gac::editor {

namespace {

constexpr double kHandlePickPixels = 9.0;
constexpr double kMoveSnap = 0.1;  // units
constexpr double kRotateSnapDeg = 15.0;

/// Points of the rotate ring about `axis` (screen space); false if mostly behind the eye.
std::vector<ImVec2> ringPoints(const ViewContext& view, const GizmoTarget& gizmo, int axis, double radius) {
  Vec3 normal = gizmo.axes[axis];
  Vec3 u = normalised(cross(normal, std::abs(normal.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0}));
  Vec3 v = cross(normal, u);
  std::vector<ImVec2> points;
  for (int i = 0; i <= 48; ++i) {
    double angle = 2.0 * kPi * i / 48.0;
    ImVec2 p;
    if (view.toScreen(gizmo.origin + (u * std::cos(angle) + v * std::sin(angle)) * radius, p)) points.push_back(p);
  }
  return points;
}

}  // namespace

/// The gizmo of the selection, drawn on `shown` (the structure at the pose the viewport shows).
GizmoTarget currentGizmoTarget(EditorState& state, const Structure& shown) {
  GizmoTarget gizmo;
  Project& project = state.project;
  if (state.active_pose.active()) {
    if (auto target = findPoseTarget(project, state.active_pose, state.active_pose_body)) {
      gizmo.kind = GizmoTarget::Kind::PoseTarget;
      gizmo.origin = targetWorldPosition(project, *target);
      gizmo.target_body = state.active_pose_body;
      gizmo.mode = state.gizmo_mode == GizmoMode::Resize ? GizmoMode::Resize : GizmoMode::Move;
    }
    return gizmo;
  }
  if (const std::size_t* primary = state.selection.primaryBody()) {
    const Body& body = shown.bodies[*primary];
    gizmo.kind = GizmoTarget::Kind::Body;
    gizmo.origin = body.position;
    gizmo.index = *primary;
    gizmo.mode = state.gizmo_mode;
    if (gizmo.mode == GizmoMode::Resize) {  // sizes are along the body's own axes
      Quat q = quatFromAngleAxis(body.orientation);
      for (int axis = 0; axis < 3; ++axis) gizmo.axes[axis] = rotate(q, unitAxis(axis));
    }
  } else if (state.selection.kind == SelectionKind::Hinge) {
    gizmo.kind = GizmoTarget::Kind::HingeAnchor;
    gizmo.index = state.selection.joint;
    gizmo.origin = shown.hinges[gizmo.index].anchor;
    gizmo.mode = GizmoMode::Move;
  }
  return gizmo;
}

/// The gizmo handle under the mouse, or -1.
int hoveredGizmoHandle(const ViewContext& view, const GizmoTarget& gizmo) {
  if (gizmo.kind == GizmoTarget::Kind::None) return -1;
  double len = view.handleLength(gizmo.origin);
  ImVec2 origin;
  if (!view.toScreen(gizmo.origin, origin)) return -1;
  int best = -1;
  double best_distance = kHandlePickPixels;
  for (int axis = 0; axis < 3; ++axis) {
    double distance = 1e9;
    if (gizmo.mode == GizmoMode::Rotate) {
      auto points = ringPoints(view, gizmo, axis, len * 0.8);
      for (std::size_t i = 1; i < points.size(); ++i)
        distance = std::min(distance, distanceToSegment(view.mouse_x, view.mouse_y, points[i - 1].x, points[i - 1].y,
                                                        points[i].x, points[i].y));
    } else {
      ImVec2 tip;
      if (!view.toScreen(gizmo.origin + gizmo.axes[axis] * len, tip)) continue;
      distance = distanceToSegment(view.mouse_x, view.mouse_y, origin.x, origin.y, tip.x, tip.y);
    }
    if (distance < best_distance) best_distance = distance, best = axis;
  }
  return best;
}

void drawGizmo(const ViewContext& view, const GizmoTarget& gizmo, int hovered, int dragging) {
  GizmoScreen& screen = view.state.gizmo_screen;
  screen = {};
  if (gizmo.kind == GizmoTarget::Kind::None) return;
  double len = view.handleLength(gizmo.origin);
  ImVec2 origin;
  if (!view.toScreen(gizmo.origin, origin)) return;
  screen.shown = true;
  screen.origin = {origin.x, origin.y, 0.0};
  for (int axis = 0; axis < 3; ++axis) {
    ImU32 colour = (axis == hovered || axis == dragging) ? kHoverColour : kAxisColours[axis];
    if (gizmo.mode == GizmoMode::Rotate) {
      auto points = ringPoints(view, gizmo, axis, len * 0.8);
      if (points.size() > 1) view.draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, 0, 2.5f);
      if (!points.empty()) screen.handles[axis] = {points[points.size() / 4].x, points[points.size() / 4].y, 0.0};
      continue;
    }
    ImVec2 tip;
    if (!view.toScreen(gizmo.origin + gizmo.axes[axis] * len, tip)) continue;
    screen.handles[axis] = {tip.x, tip.y, 0.0};
    view.draw->AddLine(origin, tip, colour, 3.0f);
    if (gizmo.mode == GizmoMode::Move) {
      view.draw->AddCircleFilled(tip, 6.0f, colour);
    } else {
      view.draw->AddRectFilled(ImVec2(tip.x - 5, tip.y - 5), ImVec2(tip.x + 5, tip.y + 5), colour);
    }
  }
  view.draw->AddCircleFilled(origin, 4.0f, IM_COL32(240, 240, 240, 255));
}

void beginGizmoDrag(ViewContext& view, const GizmoTarget& gizmo, int axis) {
  EditorState& state = view.state;
  ViewportDrag& drag = state.viewport_drag;
  Ray ray = view.mouseRay();
  drag.axis = axis;
  drag.start_mouse_x = view.mouse_x, drag.start_mouse_y = view.mouse_y;
  drag.start_position = gizmo.origin;
  drag.body = gizmo.index;
  drag.hinge_anchor = gizmo.kind == GizmoTarget::Kind::HingeAnchor;
  drag.start_parameter = axisParameterUnderRay(ray, gizmo.origin, gizmo.axes[axis], state.camera.forward()).value_or(0.0);
  if (gizmo.kind == GizmoTarget::Kind::PoseTarget) {
    auto target = findPoseTarget(state.project, state.active_pose, gizmo.target_body);
    drag.target_body = gizmo.target_body;
    drag.start_size = *target->tolerance;
    drag.kind = gizmo.mode == GizmoMode::Resize ? ViewportDragKind::ToleranceResize : ViewportDragKind::TargetMove;
    drag.target_on_axis = true;
    return;
  }
  if (gizmo.kind == GizmoTarget::Kind::HingeAnchor) {
    drag.kind = ViewportDragKind::GizmoMove;
    return;
  }
  const Body& body = state.project.structure.bodies[gizmo.index];
  drag.start_orientation = body.orientation;
  drag.start_size = body.shape == BodyShape::Sphere ? Vec3{body.radius, body.radius, body.radius} : body.half_extents;
  if (gizmo.mode == GizmoMode::Move) drag.kind = ViewportDragKind::GizmoMove;
  if (gizmo.mode == GizmoMode::Resize) drag.kind = ViewportDragKind::GizmoResize;
  if (gizmo.mode == GizmoMode::Rotate) {
    drag.kind = ViewportDragKind::GizmoRotate;
    drag.start_direction = directionInRotationPlane(ray, gizmo.origin, gizmo.axes[axis]).value_or(Vec3{1, 0, 0});
  }
}

void continueGizmoDrag(ViewContext& view, const GizmoTarget& gizmo) {
  EditorState& state = view.state;
  ViewportDrag& drag = state.viewport_drag;
  ImGuiIO& io = ImGui::GetIO();
  bool snapping = state.snap != io.KeyCtrl;
  Ray ray = view.mouseRay();
  Vec3 forward = state.camera.forward();
  Vec3 axis = gizmo.axes[drag.axis];
  auto along_axis = [&]() -> std::optional<double> {
    auto parameter = axisParameterUnderRay(ray, drag.start_position, axis, forward);
    if (!parameter) return std::nullopt;
    double delta = *parameter - drag.start_parameter;
    return snapping ? snap(delta, kMoveSnap) : delta;
  };
  Structure& structure = state.project.structure;
  switch (drag.kind) {
    case ViewportDragKind::GizmoMove:
      if (auto delta = along_axis()) {
        if (drag.hinge_anchor && drag.body < structure.hinges.size()) {
          structure.hinges[drag.body].anchor = drag.start_position + axis * *delta;
          state.noteEdit("Move hinge anchor");
        } else if (drag.body < structure.bodies.size()) {
          structure.bodies[drag.body].position = drag.start_position + axis * *delta;
          state.noteEdit("Move " + structure.bodies[drag.body].name);
        }
      }
      break;
    case ViewportDragKind::GizmoResize:
      if (auto delta = along_axis(); delta && drag.body < structure.bodies.size()) {
        Body& body = structure.bodies[drag.body];
        Body before = body;  // as the drag found it
        before.position = drag.start_position;
        if (before.shape == BodyShape::Sphere) before.radius = drag.start_size.x;
        else before.half_extents = drag.start_size;
        double size = std::max(0.02, component(drag.start_size, drag.axis) + *delta);
        body.position = drag.start_position;
        if (body.shape == BodyShape::Sphere) body.radius = size;
        else component(body.half_extents, drag.axis) = size;
        if (!state.resize_about_centre) keepBottomOnGround(body, before);
        state.noteEdit("Resize " + body.name);
      }
      break;
    case ViewportDragKind::GizmoRotate:
      if (auto direction = directionInRotationPlane(ray, drag.start_position, axis); direction && drag.body < structure.bodies.size()) {
        double angle = degrees(signedAngle(drag.start_direction, *direction, axis));
        if (snapping) angle = snap(angle, kRotateSnapDeg);
        Quat turned = quatFromAngleAxis({angle, axis}) * quatFromAngleAxis(drag.start_orientation);
        structure.bodies[drag.body].orientation = angleAxisFromQuat(turned);
        state.noteEdit("Rotate " + structure.bodies[drag.body].name);
      }
      break;
    case ViewportDragKind::TargetMove: {
      std::optional<Vec3> world;
      if (drag.target_on_axis) {
        if (auto delta = along_axis()) world = drag.start_position + axis * *delta;
      } else if (auto hit = pointOnViewPlane(ray, drag.start_point, forward)) {
        Vec3 moved = drag.start_position + (*hit - drag.start_point);
        if (snapping)
          for (int i = 0; i < 3; ++i) component(moved, i) = snap(component(moved, i), kMoveSnap);
        world = moved;
      }
      if (world) {
        PoseTarget target = ensurePoseTarget(state.project, state.active_pose, drag.target_body);
        setTargetWorldPosition(state.project, target, *world);
        state.noteEdit("Move target");
      }
      break;
    }
    case ViewportDragKind::ToleranceResize:
      if (auto delta = along_axis()) {
        if (auto target = findPoseTarget(state.project, state.active_pose, drag.target_body)) {
          component(*target->tolerance, drag.axis) = std::max(0.0, component(drag.start_size, drag.axis) + *delta);
          state.noteEdit("Resize tolerance box");
        }
      }
      break;
    case ViewportDragKind::None:
    case ViewportDragKind::Pending:
    case ViewportDragKind::Orbit:
    case ViewportDragKind::Pan: break;
  }
}

}  // namespace gac::editor
