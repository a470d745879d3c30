#include "editor/editor_actions.hpp"

#include <algorithm>
#include <cstdio>

#include "editor/debug/structure_debug.hpp"
#include "editor/edit/pose_targets.hpp"
#include "editor/edit/structure_edits.hpp"

namespace gac::editor {

void addBodyAction(EditorState& state, BodyShape shape) {
  std::optional<std::size_t> next_to;
  if (const std::size_t* primary = state.selection.primaryBody()) next_to = *primary;
  std::size_t index = addBody(state.project, shape, next_to);
  const std::string& name = state.project.structure.bodies[index].name;
  state.noteEdit("Add " + name);
  state.selection.selectBody(index);
  state.setStatus("Added " + name);
}

namespace {

void addJoint(EditorState& state, bool hinge) {
  const Selection& selection = state.selection;
  if (selection.kind != SelectionKind::Bodies || selection.bodies.size() < 2) {
    state.setStatus(std::string("Select two bodies (Ctrl+click the second) to add a ") +
                    (hinge ? "hinge" : "fixed joint"));
    return;
  }
  std::size_t a = selection.bodies[selection.bodies.size() - 2], b = selection.bodies.back();
  std::string error;
  if (hinge) {
    if (auto index = addHinge(state.project, a, b, error)) {
      const HingeJoint& added = state.project.structure.hinges[*index];
      state.noteEdit("Add " + added.name);
      state.setStatus("Added " + added.name + " where " + added.body0 + " and " + added.body1 +
                      " meet, turning about the pitch axis (X); the inspector changes it");
      state.selection.selectHinge(*index);
      return;
    }
  } else if (auto index = addFixedJoint(state.project, a, b, error)) {
    state.noteEdit("Add " + state.project.structure.fixed_joints[*index].name);
    state.setStatus("Added " + state.project.structure.fixed_joints[*index].name);
    state.selection.selectFixedJoint(*index);
    return;
  }
  state.setStatus("Cannot add the joint: " + error);
}

}  // namespace

void addHingeAction(EditorState& state) { addJoint(state, true); }
void addFixedJointAction(EditorState& state) { addJoint(state, false); }

void deleteSelectionAction(EditorState& state) {
  Selection& selection = state.selection;
  switch (selection.kind) {
    case SelectionKind::Bodies:
      deleteBodies(state.project, selection.bodies);
      state.noteEdit(selection.bodies.size() == 1 ? "Delete body" : "Delete bodies");
      break;
    case SelectionKind::Hinge:
      deleteHinge(state.project, selection.joint);
      state.noteEdit("Delete hinge");
      break;
    case SelectionKind::FixedJoint:
      deleteFixedJoint(state.project, selection.joint);
      state.noteEdit("Delete fixed joint");
      break;
    case SelectionKind::None:
      if (state.active_pose.active() && !state.active_pose_body.empty()) {
        removePoseTarget(state.project, state.active_pose, state.active_pose_body);
        state.noteEdit("Remove target");
        state.active_pose_body.clear();
      }
      return;
  }
  selection.clear();
  state.active_pose_body.clear();
}

void duplicateSelectionAction(EditorState& state) {
  if (state.selection.kind != SelectionKind::Bodies) {
    state.setStatus("Select bodies to duplicate");
    return;
  }
  auto copies = duplicateBodies(state.project, state.selection.bodies);
  state.noteEdit("Duplicate");
  state.selection.clear();
  for (std::size_t copy : copies) state.selection.toggleBody(copy);
}

void mirrorSelectionAction(EditorState& state) {
  if (state.selection.kind != SelectionKind::Bodies) {
    state.setStatus("Select bodies to mirror");
    return;
  }
  auto results = mirrorBodies(state.project, state.selection.bodies);
  if (results.empty()) {
    state.setStatus("Nothing to mirror: the selected bodies have no Left/Right or L/R in their names");
    return;
  }
  state.noteEdit("Mirror left/right");
  state.selection.clear();
  for (std::size_t index : results) state.selection.toggleBody(index);
  state.setStatus("Mirrored " + std::to_string(results.size()) + (results.size() == 1 ? " body" : " bodies") +
                  " through x = 0");
}

void frameSelectionAction(EditorState& state) {
  const Structure& structure = state.project.structure;
  std::vector<std::size_t> bodies;
  if (state.selection.kind == SelectionKind::Bodies) bodies = state.selection.bodies;
  if (bodies.empty())
    for (std::size_t i = 0; i < structure.bodies.size(); ++i) bodies.push_back(i);
  if (bodies.empty()) {
    state.camera.frame({0.0, 1.0, 0.0}, 3.0);
    return;
  }
  Vec3 low{1e30, 1e30, 1e30}, high{-1e30, -1e30, -1e30};
  for (std::size_t index : bodies) {
    const Body& body = structure.bodies[index];
    double extent = body.shape == BodyShape::Sphere ? body.radius : length(body.half_extents);
    for (int axis = 0; axis < 3; ++axis) {
      component(low, axis) = std::min(component(low, axis), component(body.position, axis) - extent);
      component(high, axis) = std::max(component(high, axis), component(body.position, axis) + extent);
    }
  }
  state.camera.frame((low + high) * 0.5, std::max(0.5, length(high - low) * 0.5));
}

void addKeyPoseAction(EditorState& state) {
  double time = newKeyPoseTime(state.project.task, state.timeline_time);
  std::size_t index = addKeyPose(state.project.task, time);
  state.noteEdit("Add key-pose");
  selectPoseAction(state, {PoseRef::Kind::KeyPose, index});
  char text[96];
  std::snprintf(text, sizeof text, "Added a key-pose at %.2f s: drag bodies to set their targets", time);
  state.setStatus(text);
}

void selectPoseAction(EditorState& state, PoseRef pose) {
  state.active_pose = pose;
  state.active_pose_body.clear();
  if (pose.active()) state.timeline_time = poseTime(state.project.task, pose);
}

void deleteActivePoseAction(EditorState& state) {
  if (state.active_pose.kind != PoseRef::Kind::KeyPose) return;
  auto& poses = state.project.task.key_poses;
  if (state.active_pose.index >= poses.size()) return;
  poses.erase(poses.begin() + static_cast<std::ptrdiff_t>(state.active_pose.index));
  state.noteEdit("Delete key-pose");
  selectPoseAction(state, {});
}

void selectBodyAction(EditorState& state, std::size_t body, bool add) {
  if (add) state.selection.toggleBody(body);
  else state.selection.selectBody(body);
  if (state.active_pose.active() && body < state.project.structure.bodies.size())
    state.active_pose_body = state.project.structure.bodies[body].name;
}

void selectHingeAction(EditorState& state, std::size_t hinge) {
  if (hinge >= state.project.structure.hinges.size()) return;
  state.selection.selectHinge(hinge);
  if (state.debug && state.debug->setCurrentJoint(static_cast<int>(hinge)))
    state.setStatus("Structure debug drives " + state.project.structure.hinges[hinge].name + " (3 / 4 / 5)");
}

}  // namespace gac::editor
