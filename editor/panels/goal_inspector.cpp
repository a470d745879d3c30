#include "editor/panels/goal_inspector.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "editor/edit/pose_targets.hpp"
#include "editor/editor_actions.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"

namespace gac::editor {

namespace {

/// Path limits of a final position goal (the thesis' max_distance, control_only_at_end, accurate).
void drawPathLimits(EditorState& state, PositionGoal& goal) {
  if (gui::editVec3InRange("Max distance from path (m)", goal.max_distance, 0.0, 1e6, 0.01f))
    state.noteEdit("Change path limits");
  gui::helpMarker("How far the body may stray, per axis, from the straight path from its start to this goal (through "
                  "its key-poses); each check that finds it further adds a penalty (Task and goals, Penalties). 0: "
                  "not checked.");
  if (gui::editAxisFlags("checked only at the end", goal.control_only_at_end)) state.noteEdit("Change path limits");
  if (gui::editAxisFlags("accurate", goal.accurate)) state.noteEdit("Change path limits");
  gui::helpMarker("Off on an axis: the path is not checked there; instead, at the end anywhere within the max "
                  "distance of the goal counts as reached.");
}

void drawTarget(EditorState& state, const std::string& body, std::size_t row) {
  Project& project = state.project;
  auto target = findPoseTarget(project, state.active_pose, body);
  if (!target) return;
  ImGui::PushID(static_cast<int>(row));
  std::string title = body.empty() ? "Centre of mass" : body;
  bool active = body == state.active_pose_body;
  if (gui::selectable((title + "##target").c_str(), active)) {
    state.active_pose_body = body;
    if (auto index = project.structure.findBody(body)) state.selection.selectBody(*index);
  }
  ImGui::Indent();
  bool absolute = *target->absolute;
  if (ImGui::Checkbox("Absolute position (else a movement)", &absolute)) {
    Vec3 world = targetWorldPosition(project, *target);
    *target->absolute = absolute;
    setTargetWorldPosition(project, *target, world);  // same place, other meaning
    state.noteEdit("Change target");
  }
  if (gui::editVec3(absolute ? "Position (m)" : "Movement (m)", *target->position)) state.noteEdit("Move target");
  if (gui::editAxisFlags("use", *target->use)) state.noteEdit("Change target axes");
  if (gui::editVec3InRange("Tolerance, half (m)", *target->tolerance, 0.0, 1e6, 0.005f)) state.noteEdit("Resize tolerance box");
  gui::helpMarker("Anywhere inside this box around the target counts as reached (half its size per axis).");
  if (state.active_pose.kind == PoseRef::Kind::Final) {
    Task& task = project.task;
    PositionGoal* goal = body.empty() ? &task.com_position_goal : nullptr;
    for (PositionGoal& candidate : task.body_position_goals)
      if (!body.empty() && candidate.body == body) goal = &candidate;
    if (goal && ImGui::TreeNode("Path limits")) {
      drawPathLimits(state, *goal);
      ImGui::TreePop();
    }
  }
  if (ImGui::SmallButton("Remove target")) {
    removePoseTarget(project, state.active_pose, body);
    state.noteEdit("Remove target");
    if (active) state.active_pose_body.clear();
  }
  ImGui::Unindent();
  ImGui::PopID();
}

}  // namespace

void drawPoseInspector(EditorState& state) {
  Project& project = state.project;
  Task& task = project.task;
  const PoseRef pose = state.active_pose;
  if (pose.kind == PoseRef::Kind::KeyPose) {
    if (pose.index >= task.key_poses.size()) return;
    ImGui::Text("Key-pose %zu", pose.index + 1);
    // Keep the key-poses in time order: a time stays between its neighbours.
    double low = pose.index > 0 ? task.key_poses[pose.index - 1].time : 0.0;
    double high = pose.index + 1 < task.key_poses.size() ? task.key_poses[pose.index + 1].time : task.duration();
    if (gui::editDouble("Time (s)", task.key_poses[pose.index].time, 0.01f, low, high, "%.2f")) {
      state.timeline_time = task.key_poses[pose.index].time;
      state.noteEdit("Move key-pose");
    }
    if (gui::button("Delete key-pose")) {
      deleteActivePoseAction(state);
      return;
    }
  } else {
    ImGui::Text("Final pose (at the end, %.2f s)", task.duration());
    ImGui::TextDisabled("Where bodies must be when the animation ends.");
  }
  ImGui::TextDisabled("Drag a body in the viewport to set its target.");
  auto bodies = poseTargetBodies(project, pose);
  for (std::size_t i = 0; i < bodies.size(); ++i) drawTarget(state, bodies[i], i);
  if (ImGui::BeginCombo("Add target", "choose a body...")) {
    auto has = [&](const std::string& name) { return std::find(bodies.begin(), bodies.end(), name) != bodies.end(); };
    if (!has("") && ImGui::Selectable("(centre of mass)")) {
      ensurePoseTarget(project, pose, "");
      state.active_pose_body = "";
      state.noteEdit("Add COM target");
    }
    for (const Body& body : project.structure.bodies)
      if (!has(body.name) && ImGui::Selectable(body.name.c_str())) {
        ensurePoseTarget(project, pose, body.name);
        state.active_pose_body = body.name;
        state.noteEdit("Add target");
      }
    ImGui::EndCombo();
  }
}

const std::string& selectedOrFirstBodyName(const EditorState& state) {
  const auto& bodies = state.project.structure.bodies;
  const std::size_t* selected = state.selection.primaryBody();
  return selected ? bodies[*selected].name : bodies.front().name;
}

void drawTaskInspector(EditorState& state) {
  Project& project = state.project;
  Task& task = project.task;
  gui::sectionTitle("Time steps",
                   "The animation is cut into steps; each controlled hinge gets its own sinusoid (amplitude, "
                   "frequency, phase) in each step. The steps add up to the animation's duration.");
  const gui::NumberListStyle steps{"Step", " (s)", "Add time step", 0.05f, 0.01, 1000.0, "%.2f", 1};
  switch (gui::editNumberList(task.time_steps, steps, task.time_steps.empty() ? 1.0 : task.time_steps.back())) {
    case gui::ListEdit::Changed:
      state.noteEdit("Change time step");
      break;
    case gui::ListEdit::Removed:
      state.noteEdit("Remove time step");
      break;
    case gui::ListEdit::Added:
      state.noteEdit("Add time step");
      break;
    case gui::ListEdit::None:
      break;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("duration %.2f s, genome %zu genes", task.duration(), task.genomeLength());

  gui::sectionTitle("Standardising values",
                   "Each goal's error is divided by one of these before the errors are added up, so that a "
                   "distance, a velocity and an energy weigh alike: an error of this size counts 1.");
  bool changed = gui::editDouble("Distance (m)", task.standard_distance, 0.1f, 1e-6, 1e9);
  changed |= gui::editDouble("Velocity (m/s)", task.standard_velocity, 0.1f, 1e-6, 1e9);
  changed |= gui::editDouble("Energy (J s)", task.standard_energy, 10.0f, 1e-6, 1e12, "%.0f");
  if (changed) state.noteEdit("Change standardising values");

  gui::sectionTitle("Centre of mass goal");
  if (ImGui::Checkbox("COM position controlled", &task.com_position_controlled)) state.noteEdit("Toggle COM goal");
  if (task.com_position_controlled) {
    PositionGoal& goal = task.com_position_goal;
    ImGui::PushID("com_position");
    changed = ImGui::Checkbox("Absolute position", &goal.absolute);
    changed |= gui::editVec3(goal.absolute ? "Target (m)" : "Movement (m)", goal.target);
    changed |= gui::editAxisFlags("use", goal.use);
    changed |= gui::editVec3InRange("Tolerance, half (m)", goal.tolerance, 0.0, 1e6, 0.005f);
    if (changed) state.noteEdit("Change COM goal");
    drawPathLimits(state, goal);
    ImGui::PopID();
  }

  gui::sectionTitle("Velocity goals");
  if (ImGui::Checkbox("COM velocity controlled", &task.com_velocity_controlled)) state.noteEdit("Toggle COM velocity goal");
  if (task.com_velocity_controlled) {
    ImGui::PushID("com_velocity");
    changed = gui::editVec3("Velocity (m/s)", task.com_velocity_goal.velocity);
    changed |= gui::editVec3InRange("Max difference (m/s)", task.com_velocity_goal.max_difference, 0.0, 1e6);
    if (changed) state.noteEdit("Change COM velocity goal");
    ImGui::PopID();
  }
  for (std::size_t i = 0; i < task.body_velocity_goals.size(); ++i) {
    VelocityGoal& goal = task.body_velocity_goals[i];
    ImGui::PushID(static_cast<int>(i));
    changed = gui::editBodyReference("Body", goal.body, project.structure, false);
    changed |= gui::editVec3("Velocity (m/s)", goal.velocity);
    changed |= gui::editVec3InRange("Max difference (m/s)", goal.max_difference, 0.0, 1e6);
    if (changed) state.noteEdit("Change velocity goal");
    if (ImGui::SmallButton("Remove velocity goal")) {
      task.body_velocity_goals.erase(task.body_velocity_goals.begin() + static_cast<std::ptrdiff_t>(i));
      state.noteEdit("Remove velocity goal");
      ImGui::PopID();
      break;
    }
    ImGui::Separator();
    ImGui::PopID();
  }
  if (ImGui::SmallButton("Add velocity goal") && !project.structure.bodies.empty()) {
    VelocityGoal goal;
    goal.body = selectedOrFirstBodyName(state);
    task.body_velocity_goals.push_back(goal);
    state.noteEdit("Add velocity goal");
  }

  gui::sectionTitle("Energy");
  if (ImGui::Checkbox("Minimise energy", &task.energy_minimised)) state.noteEdit("Toggle energy term");
  if (task.energy_minimised) {
    ImGui::TextDisabled("Weight per body (1 when not listed):");
    for (const Body& body : project.structure.bodies) {
      double weight = task.energy_weights.count(body.name) ? task.energy_weights.at(body.name) : 1.0;
      if (gui::editDouble(body.name.c_str(), weight, 0.01f, 0.0, 1000.0)) {
        task.energy_weights[body.name] = weight;
        state.noteEdit("Change energy weight");
      }
    }
  }

  gui::sectionTitle("Penalties");
  int mode = task.penalty_mode == PenaltyMode::Additive ? 0 : 1;
  if (ImGui::Combo("When a limit is exceeded", &mode, "Add a penalty, go on\0Stop the animation there\0")) {
    task.penalty_mode = mode == 0 ? PenaltyMode::Additive : PenaltyMode::Abort;
    state.noteEdit("Change penalty mode");
  }
  gui::helpMarker("Path limits (a final pose target's max distance) and velocity limits are checked every check "
                  "interval. Add: each check that finds a limit exceeded adds the penalty, and the animation goes on "
                  "(a character that falls late ranks above one that falls early). Stop: the first one ends the "
                  "animation, which then ranks behind every animation that kept its limits.");
  changed = gui::editDouble("Check interval (s)", task.penalty_check_interval, 0.005f, 0.001, 100.0);
  changed |= gui::editDouble("Penalty per violation", task.penalty_per_violation, 0.01f, 0.0, 1e6);
  if (changed) state.noteEdit("Change penalties");

  gui::sectionTitle("Controlled joints");
  for (const HingeJoint& hinge : project.structure.hinges) {
    auto& controlled = task.controlled_joints;
    bool on = std::find(controlled.begin(), controlled.end(), hinge.name) != controlled.end();
    if (ImGui::Checkbox(hinge.name.c_str(), &on)) {
      if (on) controlled.push_back(hinge.name);
      else std::erase(controlled, hinge.name);
      state.noteEdit("Toggle controlled joint");
    }
  }
}

}  // namespace gac::editor
