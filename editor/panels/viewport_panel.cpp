// The viewport: camera control, picking and selection, and 2-D overlays (joints, COM, axes,
// labels); the move/rotate/resize gizmo and the dragging of goal targets and their
// tolerance boxes are in editor/viewport/gizmo.*. The shaded 3-D scene itself is drawn by
// SceneRenderer under this transparent window.

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/model/start_overlap.hpp"
#include "editor/edit/pose_targets.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/edit/structure_edits.hpp"
#include "editor/editor_actions.hpp"
#include "editor/panels/panels.hpp"
#include "editor/validation_view.hpp"
#include "editor/viewport/gizmo.hpp"
#include "editor/viewport/picking.hpp"
#include "editor/viewport/shown_pose.hpp"

namespace gac::editor {

namespace {

constexpr double kClickSlopPixels = 3.0;
const ImU32 kHingeColour = IM_COL32(250, 205, 70, 210);
const ImU32 kFixedColour = IM_COL32(90, 215, 225, 255);
const ImU32 kTargetColour = IM_COL32(120, 235, 140, 255);
const ImU32 kProblemColour = IM_COL32(235, 60, 50, 255);
const ImU32 kSelectedHingeColour = IM_COL32(240, 80, 220, 255);  // magenta: like nothing else in the view
const ImU32 kSelectedHingeFill = IM_COL32(240, 80, 220, 55);
const ImU32 kFacingColour = IM_COL32(120, 200, 255, 255);

void drawArrowLine(const ViewContext& view, Vec3 a, Vec3 b, ImU32 colour, float thickness) {
  ImVec2 pa, pb;
  if (view.toScreen(a, pa) && view.toScreen(b, pb)) view.draw->AddLine(pa, pb, colour, thickness);
}

/// Text with a dark shadow, readable over the ground and the bodies.
void shadowedText(ImDrawList* draw, ImVec2 at, ImU32 colour, const char* text) {
  draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), text);
  draw->AddText(at, colour, text);
}

/// A filled arrowhead at `tip`, pointing away from `from` (screen pixels).
void arrowHead(ImDrawList* draw, ImVec2 from, ImVec2 tip, ImU32 colour, float size) {
  float dx = tip.x - from.x, dy = tip.y - from.y;
  const float norm = std::sqrt(dx * dx + dy * dy);
  if (norm < 1e-3f) return;
  dx /= norm, dy /= norm;
  draw->AddTriangleFilled(tip, ImVec2(tip.x - dx * size - dy * size * 0.55f, tip.y - dy * size + dx * size * 0.55f),
                          ImVec2(tip.x - dx * size + dy * size * 0.55f, tip.y - dy * size - dx * size * 0.55f), colour);
}

/// The hinge's frame for arcs: unit `axis`, `zero` across it towards the child body
/// (angle 0), `side` = axis x zero (where a positive angle turns `zero` first).
struct HingeFrame {
  Vec3 axis, zero, side;
};

HingeFrame hingeFrame(const Structure& structure, const HingeJoint& hinge) {
  HingeFrame frame;
  frame.axis = normalised(hinge.axis);
  Vec3 towards_child{0, -1, 0};
  if (auto child = structure.findBody(hinge.body1)) towards_child = structure.bodies[*child].position - hinge.anchor;
  Vec3 zero = towards_child - frame.axis * dot(towards_child, frame.axis);
  frame.zero = length(zero) > 1e-6 ? normalised(zero)
                                   : normalised(cross(frame.axis, std::abs(frame.axis.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0}));
  frame.side = cross(frame.axis, frame.zero);
  return frame;
}

constexpr double kHingeHalfLength = 0.45;  // world length of a hinge axis line each side of its anchor

/// The hinge under the mouse: its anchor dot or its axis line, nearest first.
std::optional<std::size_t> hoveredHinge(const ViewContext& view) {
  const auto& hinges = view.shown->hinges;
  std::optional<std::size_t> best;
  double best_distance = 6.0;
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    const Vec3 axis = normalised(hinges[i].axis);
    ImVec2 a, b, c;
    if (!view.toScreen(hinges[i].anchor, c)) continue;
    double distance = std::hypot(c.x - view.mouse_x, c.y - view.mouse_y) - 3.0;  // the dot counts first
    if (view.toScreen(hinges[i].anchor - axis * kHingeHalfLength, a) && view.toScreen(hinges[i].anchor + axis * kHingeHalfLength, b))
      distance = std::min(distance, distanceToSegment(view.mouse_x, view.mouse_y, a.x, a.y, b.x, b.y));
    if (distance < best_distance) best_distance = distance, best = i;
  }
  return best;
}

/// What a hinge is, in a line: for hover tooltips and labels.
std::string hingeSummary(const HingeJoint& hinge) {
  const Vec3 unit = normalised(hinge.axis);
  const char* axis = unit == Vec3{1, 0, 0} ? "pitch (X)" : unit == Vec3{0, 1, 0} ? "yaw (Y)" : unit == Vec3{0, 0, 1} ? "roll (Z)" : "a custom axis";
  char limits[64];
  if (hinge.isLimited()) std::snprintf(limits, sizeof limits, "%.0f..%.0f deg", hinge.limit_low_deg, hinge.limit_high_deg);
  else std::snprintf(limits, sizeof limits, "unlimited");
  return hinge.body0 + " - " + hinge.body1 + ", turns about " + axis + ", " + limits;
}

/// The limit arc in the plane across the axis, from the low to the high limit.
void drawLimitArc(const ViewContext& view, const HingeJoint& hinge, const HingeFrame& frame, double radius, ImU32 fill,
                  ImU32 edge) {
  ImVec2 centre;
  if (!view.toScreen(hinge.anchor, centre)) return;
  std::vector<ImVec2> arc{centre};
  for (int step = 0; step <= 32; ++step) {
    double angle = radians(hinge.limit_low_deg + (hinge.limit_high_deg - hinge.limit_low_deg) * step / 32.0);
    ImVec2 p;
    if (view.toScreen(hinge.anchor + (frame.zero * std::cos(angle) + frame.side * std::sin(angle)) * radius, p)) arc.push_back(p);
  }
  arc.push_back(centre);
  // A fan from the anchor: the arc need not be convex on screen.
  for (std::size_t i = 1; i + 2 < arc.size(); ++i) view.draw->AddTriangleFilled(centre, arc[i], arc[i + 1], fill);
  view.draw->AddPolyline(arc.data(), static_cast<int>(arc.size()), edge, 0, 1.5f);
}

/// The positive direction of a highlighted hinge: an arrowhead on the axis' positive end
/// and a curved arrow around it turning the right-hand way (body 1 relative to body 0).
void drawPositiveDirection(const ViewContext& view, const HingeJoint& hinge, const HingeFrame& frame, ImU32 colour) {
  ImVec2 from, tip;
  if (view.toScreen(hinge.anchor + frame.axis * (kHingeHalfLength * 0.6), from) &&
      view.toScreen(hinge.anchor + frame.axis * (kHingeHalfLength + 0.08), tip)) {
    view.draw->AddLine(from, tip, colour, 3.5f);
    arrowHead(view.draw, from, tip, colour, 12.0f);
  }
  // The curved arrow sits part way along the positive axis, so that it does not hide the arc.
  const Vec3 centre = hinge.anchor + frame.axis * (kHingeHalfLength * 0.55);
  const double radius = 0.16;
  std::vector<ImVec2> points;
  for (int step = 0; step <= 24; ++step) {
    const double angle = radians(30.0 + 240.0 * step / 24.0);
    ImVec2 p;
    if (view.toScreen(centre + (frame.zero * std::cos(angle) + frame.side * std::sin(angle)) * radius, p)) points.push_back(p);
  }
  if (points.size() < 3) return;
  view.draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, 0, 2.5f);
  arrowHead(view.draw, points[points.size() - 2], points.back(), colour, 10.0f);
}

/// Hinge axes (the selected one, or the one structure debug drives, highlighted with its
/// positive direction, limit arc and name; the one under the mouse named in a tooltip),
/// fixed joints as links between the bodies.
void drawJoints(const ViewContext& view, bool viewport_hovered) {
  EditorState& state = view.state;
  const Structure& structure = *view.shown;
  // An index, not an optional: GCC 12 wrongly thinks a compared optional may be uninitialised.
  long hovered = -1;
  if (viewport_hovered && state.viewport_drag.kind == ViewportDragKind::None)
    if (auto hinge = hoveredHinge(view)) hovered = static_cast<long>(*hinge);
  const int driven = state.debug && !state.debug->currentJointName().empty() ? state.debug->currentJoint() : -1;
  // Highlighted hinges last, so that they are drawn over the others.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < structure.hinges.size(); ++i) order.push_back(i);
  auto highlighted = [&](std::size_t i) {
    return (state.selection.kind == SelectionKind::Hinge && state.selection.joint == i) || static_cast<int>(i) == driven;
  };
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return !highlighted(i); });
  for (std::size_t i : order) {
    const HingeJoint& hinge = structure.hinges[i];
    if (length(hinge.axis) == 0.0) continue;
    const HingeFrame frame = hingeFrame(structure, hinge);
    const bool strong = highlighted(i);
    const bool under_mouse = hovered == static_cast<long>(i);
    const ImU32 colour = strong ? kSelectedHingeColour : (under_mouse ? kHoverColour : kHingeColour);
    drawArrowLine(view, hinge.anchor - frame.axis * kHingeHalfLength, hinge.anchor + frame.axis * kHingeHalfLength, colour,
                  strong ? 3.5f : (under_mouse ? 3.0f : 1.5f));
    ImVec2 anchor;
    if (!view.toScreen(hinge.anchor, anchor)) continue;
    view.draw->AddCircleFilled(anchor, strong ? 6.0f : 4.0f, colour);
    if (strong) {
      if (hinge.isLimited()) drawLimitArc(view, hinge, frame, 0.38, kSelectedHingeFill, kSelectedHingeColour);
      drawPositiveDirection(view, hinge, frame, kSelectedHingeColour);
      std::string label = hinge.name + (static_cast<int>(i) == driven ? "  (driven)" : "");
      shadowedText(view.draw, ImVec2(anchor.x + 10, anchor.y + 6), kSelectedHingeColour, label.c_str());
      continue;
    }
    // The limit arcs of hinges next to the selected bodies (on a whole humanoid, all of them would hide it).
    auto body0 = structure.findBody(hinge.body0), body1 = structure.findBody(hinge.body1);
    bool near_selection = (body0 && state.selection.hasBody(*body0)) || (body1 && state.selection.hasBody(*body1));
    if (hinge.isLimited() && (near_selection || structure.hinges.size() <= 3))
      drawLimitArc(view, hinge, frame, 0.3, IM_COL32(250, 205, 70, 30), IM_COL32(250, 205, 70, 130));
  }
  if (hovered >= 0) {
    state.viewport_hover = {ViewportHover::Kind::Hinge, static_cast<std::size_t>(hovered)};
    const HingeJoint& hinge = structure.hinges[static_cast<std::size_t>(hovered)];
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(hinge.name.c_str());
    ImGui::TextDisabled("%s", hingeSummary(hinge).c_str());
    ImGui::EndTooltip();
  }
  for (std::size_t i = 0; i < structure.fixed_joints.size(); ++i) {
    const FixedJoint& joint = structure.fixed_joints[i];
    auto a = structure.findBody(joint.body0), b = structure.findBody(joint.body1);
    if (!a || !b) continue;
    bool selected = view.state.selection.kind == SelectionKind::FixedJoint && view.state.selection.joint == i;
    Vec3 pa = structure.bodies[*a].position, pb = structure.bodies[*b].position;
    ImU32 colour = selected ? kHoverColour : kFixedColour;
    drawArrowLine(view, pa, pb, colour, selected ? 3.0f : 2.0f);
    ImVec2 middle;
    if (view.toScreen((pa + pb) * 0.5, middle)) {
      float s = selected ? 7.0f : 5.5f;
      view.draw->AddQuadFilled(ImVec2(middle.x, middle.y - s), ImVec2(middle.x + s, middle.y), ImVec2(middle.x, middle.y + s),
                               ImVec2(middle.x - s, middle.y), colour);
    }
  }
}

/// A red mark over every body with a problem, saying what it is for a body that starts
/// inside the ground (whose footprint on the ground is outlined) or inside another body;
/// hovering the mark lists the problems. Problems concern the start pose: not drawn while
/// an animation or a simulation is shown.
void drawBodyProblems(const ViewContext& view) {
  if (view.posed) return;
  const EditorState& state = view.state;
  const Structure& structure = state.project.structure;
  std::vector<std::string> captions(structure.bodies.size());
  std::vector<char> in_ground(structure.bodies.size(), 0);
  for (const StartOverlap& overlap : findStartOverlaps(state.project)) {
    std::string& caption = captions[overlap.body];
    caption += (caption.empty() ? "" : ", ") +
               (overlap.other ? "inside " + structure.bodies[*overlap.other].name : std::string("in the ground"));
    if (!overlap.other) in_ground[overlap.body] = 1;
  }
  for (std::size_t i = 0; i < structure.bodies.size(); ++i) {
    auto problems = problemsAbout(state.diagnostics, ProblemSubject::Body, i);
    if (problems.empty()) continue;
    const Body& body = structure.bodies[i];
    const PlacedShape shape = placedShape(body);
    if (in_ground[i]) {
      // Where the body goes through the ground (its bounding footprint at y = 0).
      const double hx = halfExtentAlong(shape, {1, 0, 0}), hz = halfExtentAlong(shape, {0, 0, 1});
      const Vec3 c{body.position.x, 0.0, body.position.z};
      Vec3 corners[4] = {c + Vec3{-hx, 0, -hz}, c + Vec3{hx, 0, -hz}, c + Vec3{hx, 0, hz}, c + Vec3{-hx, 0, hz}};
      for (int k = 0; k < 4; ++k) drawArrowLine(view, corners[k], corners[(k + 1) % 4], kProblemColour, 2.5f);
    }
    ImVec2 mark;
    if (!view.toScreen(body.position + Vec3{0, halfExtentAlong(shape, {0, 1, 0}), 0}, mark)) continue;
    mark.y -= 14.0f;
    view.draw->AddCircleFilled(mark, 9.0f, kProblemColour);
    ImVec2 bang = ImGui::CalcTextSize("!");
    view.draw->AddText(ImVec2(mark.x - bang.x * 0.5f, mark.y - bang.y * 0.5f), IM_COL32(255, 255, 255, 255), "!");
    const std::string caption = captions[i].empty() ? "problem" : captions[i];
    shadowedText(view.draw, ImVec2(mark.x + 13, mark.y - bang.y * 0.5f), IM_COL32(255, 120, 105, 255), caption.c_str());
    if (std::hypot(view.mouse_x - mark.x, view.mouse_y - mark.y) <= 10.0) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
      for (const Diagnostic* problem : problems) ImGui::TextUnformatted(problem->message.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
}

/// Which way the character faces: an arrow on the ground in front of it, along +Z.
void drawFacingArrow(const ViewContext& view) {
  const Structure& structure = *view.shown;
  if (view.posed || structure.bodies.empty()) return;
  double min_x = 1e300, max_x = -1e300, max_z = -1e300, min_z = 1e300;
  for (const Body& body : structure.bodies) {
    if (body.is_static) continue;
    const PlacedShape shape = placedShape(body);
    const double hx = halfExtentAlong(shape, {1, 0, 0}), hz = halfExtentAlong(shape, {0, 0, 1});
    min_x = std::min(min_x, body.position.x - hx), max_x = std::max(max_x, body.position.x + hx);
    min_z = std::min(min_z, body.position.z - hz), max_z = std::max(max_z, body.position.z + hz);
  }
  if (min_x > max_x) return;
  const double size = std::max(max_x - min_x, max_z - min_z);
  const double length = std::clamp(size * 0.5, 0.5, 2.0);
  const Vec3 start{(min_x + max_x) * 0.5, 0.005, max_z + 0.15};
  const Vec3 end = start + Vec3{0, 0, length};
  ImVec2 a, b;
  if (!view.toScreen(start, a) || !view.toScreen(end, b)) return;
  view.state.facing_arrow_screen = {{a.x, a.y, 0.0}, {b.x, b.y, 0.0}};
  view.draw->AddLine(a, b, kFacingColour, 3.0f);
  arrowHead(view.draw, a, b, kFacingColour, 14.0f);
  // The label beyond the tip, on whichever side the arrow points.
  const char* label = "front (+Z)";
  const ImVec2 text = ImGui::CalcTextSize(label);
  const float along = std::hypot(b.x - a.x, b.y - a.y);
  const float dx = along > 1e-3f ? (b.x - a.x) / along : 1.0f, dy = along > 1e-3f ? (b.y - a.y) / along : 0.0f;
  ImVec2 at(b.x + dx * 10.0f - (dx < 0 ? text.x : 0.0f), b.y + dy * 10.0f - text.y * 0.5f);
  shadowedText(view.draw, at, kFacingColour, label);
}

/// The name of the body under the mouse, beside the pointer (when no hinge is hovered).
void drawHoveredBodyName(const ViewContext& view, bool hovered) {
  EditorState& state = view.state;
  if (!hovered || state.viewport_drag.kind != ViewportDragKind::None || state.viewport_hover.kind != ViewportHover::Kind::None)
    return;
  auto hit = pickBody(view.mouseRay(), *view.shown);
  if (!hit) return;
  state.viewport_hover = {ViewportHover::Kind::Body, hit->body};
  shadowedText(view.draw, ImVec2(static_cast<float>(view.mouse_x) + 14, static_cast<float>(view.mouse_y) + 4),
               IM_COL32(240, 240, 240, 255), view.shown->bodies[hit->body].name.c_str());
}

void drawCentreOfMass(const ViewContext& view) {
  if (view.shown->bodies.empty()) return;
  Vec3 com = centreOfMass(*view.shown);
  ImVec2 p, ground;
  if (!view.toScreen(com, p)) return;
  if (view.toScreen({com.x, 0.0, com.z}, ground))
    view.draw->AddLine(p, ground, IM_COL32(255, 255, 255, 70), 1.0f);
  view.draw->AddCircleFilled(p, 7.0f, IM_COL32(20, 20, 20, 220));
  view.draw->PathArcTo(p, 7.0f, 0.0f, 1.5708f);
  view.draw->PathLineTo(p);
  view.draw->PathFillConvex(IM_COL32(255, 255, 255, 230));
  view.draw->PathArcTo(p, 7.0f, 3.14159f, 4.7124f);
  view.draw->PathLineTo(p);
  view.draw->PathFillConvex(IM_COL32(255, 255, 255, 230));
  view.draw->AddCircle(p, 7.0f, IM_COL32(255, 255, 255, 230), 0, 1.5f);
}

/// The twelve edges of the tolerance boxes (and target crosses) of the pose being edited.
void drawPoseTargets(const ViewContext& view) {
  EditorState& state = view.state;
  if (!state.active_pose.active()) return;
  for (const std::string& body : poseTargetBodies(state.project, state.active_pose)) {
    auto target = findPoseTarget(state.project, state.active_pose, body);
    if (!target) continue;
    Vec3 centre = targetWorldPosition(state.project, *target);
    Vec3 h = *target->tolerance;
    bool active = body == state.active_pose_body;
    ImU32 colour = active ? kHoverColour : kTargetColour;
    Vec3 corners[8];
    for (int i = 0; i < 8; ++i)
      corners[i] = centre + Vec3{(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z};
    for (int i = 0; i < 8; ++i)
      for (int bit : {1, 2, 4})
        if (!(i & bit)) drawArrowLine(view, corners[i], corners[i | bit], colour, active ? 2.0f : 1.2f);
    ImVec2 p;
    if (view.toScreen(centre, p)) {
      view.draw->AddLine(ImVec2(p.x - 5, p.y), ImVec2(p.x + 5, p.y), colour, 1.5f);
      view.draw->AddLine(ImVec2(p.x, p.y - 5), ImVec2(p.x, p.y + 5), colour, 1.5f);
      // A line from where the body starts to its target shows the movement asked for.
      ImVec2 start;
      if (view.toScreen(startPosition(state.project, body), start))
        view.draw->AddLine(start, p, IM_COL32(120, 235, 140, 110), 1.0f);
      if (body.empty()) view.draw->AddText(ImVec2(p.x + 8, p.y - 8), colour, "COM target");
    }
  }
}

/// The world axes in the bottom-left corner, turning with the camera.
void drawAxisTriad(const ViewContext& view) {
  ImVec2 centre(static_cast<float>(view.rect.x + 42), static_cast<float>(view.rect.y + view.rect.height - 42));
  const char* names[3] = {"X", "Y", "Z"};
  Vec3 right = view.state.camera.right(), up = view.state.camera.up();
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 a = unitAxis(axis);
    ImVec2 tip(centre.x + static_cast<float>(dot(a, right) * 28.0), centre.y - static_cast<float>(dot(a, up) * 28.0));
    view.draw->AddLine(centre, tip, kAxisColours[axis], 2.5f);
    view.draw->AddText(ImVec2(tip.x - 4, tip.y - 8), kAxisColours[axis], names[axis]);
  }
}

void drawViewportCaption(const ViewContext& view) {
  EditorState& state = view.state;
  char text[256];
  const char* mode = state.gizmo_mode == GizmoMode::Move ? "Move (W)" : state.gizmo_mode == GizmoMode::Rotate ? "Rotate (E)" : "Resize (R)";
  if (state.active_pose.kind == PoseRef::Kind::Final)
    std::snprintf(text, sizeof text, "Final pose at %.2f s: drag a body to set where it must end", state.project.task.duration());
  else if (state.active_pose.kind == PoseRef::Kind::KeyPose)
    std::snprintf(text, sizeof text, "Key-pose %zu at %.2f s: drag a body to set its target", state.active_pose.index + 1,
                  poseTime(state.project.task, state.active_pose));
  else if (view.posed)
    // The gizmo would edit the document's start pose, which is not the one shown.
    std::snprintf(text, sizeof text, "Watching the animation: the gizmo is off (Final pose edits goals)");
  else
    std::snprintf(text, sizeof text, "Perspective  |  %s  |  F frame  |  drag: orbit, middle/shift: pan, wheel: zoom", mode);
  ImVec2 at(static_cast<float>(view.rect.x + 10), static_cast<float>(view.rect.y + 8));
  view.draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 160), text);
  view.draw->AddText(at, IM_COL32(230, 232, 236, 230), text);
}

/// The body (or COM, "") whose ghost or body the ray hits in the pose being edited.
std::optional<std::string> pickInPose(EditorState& state, const Ray& ray) {
  std::optional<std::string> best;
  double best_distance = 1e30;
  for (const std::string& name : poseTargetBodies(state.project, state.active_pose)) {
    auto target = findPoseTarget(state.project, state.active_pose, name);
    Vec3 at = targetWorldPosition(state.project, *target);
    std::optional<double> t;
    if (name.empty()) {
      t = intersectSphere(ray, at, 0.25);
    } else if (auto index = state.project.structure.findBody(name)) {
      Body ghost = state.project.structure.bodies[*index];
      ghost.position = at;
      t = intersectBody(ray, ghost);
    }
    if (t && *t < best_distance) best_distance = *t, best = name;
  }
  if (auto hit = pickBody(ray, state.project.structure); hit && hit->distance < best_distance)
    best = state.project.structure.bodies[hit->body].name;
  return best;
}

/// The hinge whose anchor is under the mouse, if any.
std::optional<std::size_t> pickHingeAnchor(const ViewContext& view) {
  const auto& hinges = view.shown->hinges;
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    ImVec2 p;
    if (view.toScreen(hinges[i].anchor, p) && std::hypot(p.x - view.mouse_x, p.y - view.mouse_y) < 7.0) return i;
  }
  return std::nullopt;
}

/// A press that did not become a drag: select what is under the mouse.
void clickAt(ViewContext& view) {
  EditorState& state = view.state;
  bool add = ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyShift;
  Ray ray = view.mouseRay();
  if (state.active_pose.active()) {
    if (auto name = pickInPose(state, ray)) {
      state.active_pose_body = *name;
      if (auto index = state.project.structure.findBody(*name)) state.selection.selectBody(*index);
      else state.selection.clear();
    } else {
      state.active_pose_body.clear();
      state.selection.clear();
    }
    return;
  }
  if (auto hinge = pickHingeAnchor(view)) {
    selectHingeAction(state, *hinge);
    return;
  }
  if (auto hit = pickBody(ray, *view.shown)) selectBodyAction(state, hit->body, add);
  else if (!add) state.selection.clear();
}

void handleMouse(ViewContext& view, const GizmoTarget& gizmo, bool hovered, int hovered_axis) {
  EditorState& state = view.state;
  ViewportDrag& drag = state.viewport_drag;
  ImGuiIO& io = ImGui::GetIO();
  if (hovered && io.MouseWheel != 0.0f) state.camera.zoom(io.MouseWheel);

  bool left_pressed = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  bool right_pressed = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right);
  bool middle_pressed = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
  if (drag.kind == ViewportDragKind::None) {
    if (left_pressed && hovered_axis >= 0) {
      beginGizmoDrag(view, gizmo, hovered_axis);
    } else if (left_pressed) {
      drag = {};
      drag.kind = ViewportDragKind::Pending;
      drag.start_mouse_x = view.mouse_x, drag.start_mouse_y = view.mouse_y;
      if (state.active_pose.active() && !io.KeyShift) {
        if (auto name = pickInPose(state, view.mouseRay())) {
          drag.pressed_on_body = true;
          drag.target_body = *name;
          auto existing = findPoseTarget(state.project, state.active_pose, *name);
          drag.start_position = existing ? targetWorldPosition(state.project, *existing) : startPosition(state.project, *name);
          drag.start_point = pointOnViewPlane(view.mouseRay(), drag.start_position, state.camera.forward()).value_or(drag.start_position);
        }
      }
    } else if (right_pressed) {
      drag = {};
      drag.kind = ViewportDragKind::Orbit;
    } else if (middle_pressed) {
      drag = {};
      drag.kind = ViewportDragKind::Pan;
    }
    return;
  }

  bool any_down = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
  if (drag.kind == ViewportDragKind::Pending) {
    double moved = std::hypot(view.mouse_x - drag.start_mouse_x, view.mouse_y - drag.start_mouse_y);
    if (!io.MouseDown[0]) {
      clickAt(view);
      drag = {};
      return;
    }
    if (moved < kClickSlopPixels) return;
    if (drag.pressed_on_body) {
      drag.kind = ViewportDragKind::TargetMove;
      drag.target_on_axis = false;
      state.active_pose_body = drag.target_body;
      if (auto index = state.project.structure.findBody(drag.target_body)) state.selection.selectBody(*index);
    } else {
      drag.kind = io.KeyShift ? ViewportDragKind::Pan : ViewportDragKind::Orbit;
    }
  }
  if (!any_down) {
    drag = {};
    return;
  }
  if (drag.kind == ViewportDragKind::Orbit) state.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  else if (drag.kind == ViewportDragKind::Pan) state.camera.pan(io.MouseDelta.x, io.MouseDelta.y, view.rect.height);
  else continueGizmoDrag(view, gizmo);
}

}  // namespace

void drawViewportPanel(EditorState& state) {
  const PixelRect& rect = state.viewport_rect;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(rect.x), static_cast<float>(rect.y)));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(rect.width), static_cast<float>(rect.height)));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                           ImGuiWindowFlags_NoScrollWithMouse;
  ImGui::Begin("Viewport", nullptr, flags);
  ImGui::PopStyleVar(2);
  ImGui::InvisibleButton("##viewport", ImVec2(static_cast<float>(rect.width), static_cast<float>(rect.height)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  bool hovered = ImGui::IsItemHovered();

  const std::vector<BodyPlacement> placements = shownPlacements(state);
  Structure shown = posedStructure(state.project.structure, placements);
  ViewContext view{state, rect, ImGui::GetWindowDrawList(), ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y,
                   &shown, placements.size() == state.project.structure.bodies.size() && !placements.empty()};
  GizmoTarget gizmo = currentGizmoTarget(state, shown);
  // While an animation plays the gizmo follows the body but does not drag: a drag edits the
  // document pose, which is not the one shown.
  bool gizmo_usable = hovered && !view.posed && state.viewport_drag.kind == ViewportDragKind::None;
  int hovered_axis = gizmo_usable ? hoveredGizmoHandle(view, gizmo) : -1;
  handleMouse(view, gizmo, hovered, hovered_axis);
  // The drag may have moved it (or changed the structure).
  shown = posedStructure(state.project.structure, placements);
  gizmo = currentGizmoTarget(state, shown);

  state.viewport_hover = {};
  state.facing_arrow_screen = {};
  drawFacingArrow(view);
  // A hinge's anchor gizmo goes under the hinge, whose highlight (positive arrow, arc) it would hide.
  const bool gizmo_under = gizmo.kind == GizmoTarget::Kind::HingeAnchor;
  bool gizmo_dragging = state.viewport_drag.kind != ViewportDragKind::None &&
                        state.viewport_drag.kind != ViewportDragKind::Pending &&
                        state.viewport_drag.kind != ViewportDragKind::Orbit && state.viewport_drag.kind != ViewportDragKind::Pan;
  if (gizmo_under) drawGizmo(view, gizmo, hovered_axis, gizmo_dragging ? state.viewport_drag.axis : -1);
  if (state.show_joints) drawJoints(view, hovered);
  drawHoveredBodyName(view, hovered);
  if (state.show_com) drawCentreOfMass(view);
  drawBodyProblems(view);
  if (state.show_goals) drawPoseTargets(view);
  if (!gizmo_under) drawGizmo(view, gizmo, hovered_axis, gizmo_dragging ? state.viewport_drag.axis : -1);
  drawAxisTriad(view);
  drawViewportCaption(view);
  ImGui::End();
}

}  // namespace gac::editor
