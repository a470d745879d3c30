// The inspector: every field of what is selected (body, hinge, fixed joint, or the
// pose being edited), then the task's goals and the scene. Problems appear in red
// under the element they concern.

#include <imgui.h>

#include <algorithm>

#include "editor/edit/structure_edits.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/goal_inspector.hpp"
#include "editor/panels/panels.hpp"
#include "editor/validation_view.hpp"

namespace gac::editor {

namespace {

void drawBodyInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  Body& body = project.structure.bodies[index];
  ImGui::TextDisabled("Body %zu", index + 1);
  gui::problemList(problemsAbout(state.diagnostics, ProblemSubject::Body, index));
  std::string name = body.name;
  if (gui::editText("Name", name)) {
    if (renameBody(project, index, name)) state.noteEdit("Rename body");
    else state.setStatus(name.empty() ? "A body needs a name" : "The name \"" + name + "\" is taken");
  }
  Body& b = project.structure.bodies[index];  // the rename may not move it, but be explicit
  const Body before = b;  // a resize keeps a body on the ground from sinking into it
  auto resized = [&](const char* label) {
    if (!state.resize_about_centre) keepBottomOnGround(b, before);
    state.noteEdit(label + b.name);
  };
  int shape = b.shape == BodyShape::Box ? 0 : 1;
  if (ImGui::Combo("Shape", &shape, "Box\0Sphere\0")) {
    b.shape = shape == 0 ? BodyShape::Box : BodyShape::Sphere;
    resized("Change shape of ");
  }
  float colour[3] = {b.colour.r, b.colour.g, b.colour.b};
  if (ImGui::ColorEdit3("Colour", colour)) {
    b.colour = {colour[0], colour[1], colour[2]};
    state.noteEdit("Change colour");
  }
  if (gui::editText("Material", b.material)) state.noteEdit("Change material");
  if (gui::editVec3("Position (m)", b.position)) state.noteEdit("Move " + b.name);
  if (gui::editDouble("Angle (deg)", b.orientation.angle_deg, 0.5f, -360.0, 360.0, "%.1f")) state.noteEdit("Rotate " + b.name);
  if (gui::editVec3("Axis", b.orientation.axis)) state.noteEdit("Rotate " + b.name);
  if (b.shape == BodyShape::Box) {
    if (gui::editVec3("Half-extents (m)", b.half_extents, 0.005f)) resized("Resize ");
  } else if (gui::editDouble("Radius (m)", b.radius, 0.005f, 0.001, 100.0)) {
    resized("Resize ");
  }
  gui::checkbox("Resize about the centre", &state.resize_about_centre);
  gui::helpMarker("Off: resizing a body that stands on the ground (here or with the R gizmo) keeps its bottom "
                  "on the ground. On: the centre stays where it is, and the body may sink into the ground.");
  if (gui::editDouble("Mass (kg)", b.mass, 0.05f, 0.0, 1e6)) state.noteEdit("Change mass");
  if (gui::editVec3("COM offset (m)", b.com_offset)) state.noteEdit("Change COM offset");
  if (ImGui::Checkbox("Static (never moves)", &b.is_static)) state.noteEdit("Toggle static");
  auto& weights = project.task.energy_weights;
  double weight = weights.count(b.name) ? weights.at(b.name) : 1.0;
  if (gui::editDouble("Energy weight", weight, 0.01f, 0.0, 1000.0)) {
    weights[b.name] = weight;
    state.noteEdit("Change energy weight");
  }
}

void drawHingeInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  HingeJoint& hinge = project.structure.hinges[index];
  ImGui::TextDisabled("Hinge joint %zu", index + 1);
  gui::problemList(problemsAbout(state.diagnostics, ProblemSubject::Hinge, index));
  std::string name = hinge.name;
  if (gui::editText("Name", name)) {
    if (renameHinge(project, index, name)) state.noteEdit("Rename hinge");
    else state.setStatus(name.empty() ? "A joint needs a name" : "The name \"" + name + "\" is taken");
  }
  HingeJoint& h = project.structure.hinges[index];
  // The axis first: it decides how the joint moves, and a new hinge is pitch until told otherwise.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Turns about");
  const Vec3 unit = normalize(h.axis);
  for (HingeAxis choice : {HingeAxis::Pitch, HingeAxis::Yaw, HingeAxis::Roll}) {
    static const char* const kNames[] = {"Pitch (X)", "Yaw (Y)", "Roll (Z)"};
    ImGui::SameLine();
    const Vec3 axis = hingeAxisVector(choice);
    if (gui::radioButton(kNames[static_cast<int>(choice)], unit == axis)) {
      h.axis = axis;
      state.noteEdit("Change hinge axis");
    }
  }
  gui::helpMarker("Pitch: the character's left-right axis X (it faces +Z): a knee, an elbow, a nod. Yaw: the "
                  "up axis Y: turning the head. Roll: the forward axis Z: leaning to the side. The positive "
                  "direction turns body 1 relative to body 0 by the right-hand rule (the arrow in the viewport).");
  if (gui::editVec3("Axis", h.axis)) state.noteEdit("Change hinge axis");
  if (gui::editVec3("Anchor (m)", h.anchor)) state.noteEdit("Move hinge anchor");
  if (gui::editBodyReference("Body 0 (parent)", h.body0, project.structure, false)) state.noteEdit("Change hinge bodies");
  if (gui::editBodyReference("Body 1 (child)", h.body1, project.structure, false)) state.noteEdit("Change hinge bodies");
  if (gui::editDouble("Low limit (deg)", h.limit_low_deg, 0.5f, -180.0, 180.0, "%.1f")) state.noteEdit("Change limits");
  if (gui::editDouble("High limit (deg)", h.limit_high_deg, 0.5f, -180.0, 180.0, "%.1f")) state.noteEdit("Change limits");
  if (!h.isLimited()) ImGui::TextDisabled("Equal limits: the hinge turns freely");
  if (gui::editDouble("Max motor torque", h.max_force, 0.5f, 0.0, 1e6, "%.1f")) state.noteEdit("Change max torque");
  auto& controlled = project.task.controlled_joints;
  bool is_controlled = std::find(controlled.begin(), controlled.end(), h.name) != controlled.end();
  if (ImGui::Checkbox("Controlled by the GA", &is_controlled)) {
    if (is_controlled) controlled.push_back(h.name);
    else std::erase(controlled, h.name);
    state.noteEdit("Toggle controlled joint");
  }
}

void drawFixedJointInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  FixedJoint& joint = project.structure.fixed_joints[index];
  ImGui::TextDisabled("Fixed joint %zu", index + 1);
  gui::problemList(problemsAbout(state.diagnostics, ProblemSubject::FixedJoint, index));
  if (gui::editText("Name", joint.name)) state.noteEdit("Rename fixed joint");
  if (gui::editBodyReference("Body 0", joint.body0, project.structure, false)) state.noteEdit("Change fixed joint");
  if (gui::editBodyReference("Body 1", joint.body1, project.structure, false)) state.noteEdit("Change fixed joint");
}

void drawSceneInspector(EditorState& state) {
  Scene& scene = state.project.scene;
  gui::problemList(problemsAbout(state.diagnostics, ProblemSubject::Scene));
  bool changed = gui::editVec3("Gravity", scene.gravity, 0.05f);
  changed |= ImGui::Checkbox("Ground plane", &scene.has_ground);
  changed |= gui::editDouble("Static friction", scene.ground_static_friction, 0.01f, 0.0, 10.0);
  changed |= gui::editDouble("Dynamic friction", scene.ground_dynamic_friction, 0.01f, 0.0, 10.0);
  changed |= gui::editDouble("Restitution", scene.ground_restitution, 0.01f, 0.0, 1.0);
  changed |= gui::editDouble("Physics step (s)", scene.physics_step, 0.0001f, 1e-5, 0.1, "%.5f");
  changed |= gui::editDouble("Control interval (s)", scene.control_interval, 0.001f, 1e-4, 1.0, "%.4f");
  changed |= gui::editInt("Solver iterations", scene.solver_iterations, 1, 1000);
  changed |= gui::editDouble("Playback rate (fps)", scene.playback_rate, 0.5f, 1.0, 1000.0, "%.1f");
  changed |= gui::editDouble("Blow-up speed", scene.blow_up_speed, 1.0f, 1.0, 1e6, "%.1f");
  int mode = scene.uncontrolled_joints == UncontrolledJointMode::Hold ? 0 : 1;
  if (ImGui::Combo("Uncontrolled joints", &mode, "Hold (motor at zero velocity)\0Passive (swing freely)\0")) {
    scene.uncontrolled_joints = mode == 0 ? UncontrolledJointMode::Hold : UncontrolledJointMode::Passive;
    changed = true;
  }
  if (changed) state.noteEdit("Change scene");
}

}  // namespace

void drawInspectorPanel(EditorState& state) {
  ImGui::PushItemWidth(-140.0f);
  const Selection& selection = state.selection;
  const std::size_t* primary = selection.primaryBody();
  if (state.active_pose.active()) {
    drawPoseInspector(state);
    ImGui::Separator();
  }
  if (primary && !state.active_pose.active()) drawBodyInspector(state, *primary);
  else if (selection.kind == SelectionKind::Hinge) drawHingeInspector(state, selection.joint);
  else if (selection.kind == SelectionKind::FixedJoint) drawFixedJointInspector(state, selection.joint);
  else if (!state.active_pose.active()) ImGui::TextDisabled("Select a body or joint to edit it.");
  ImGui::Spacing();
  if (ImGui::CollapsingHeader("Task and goals")) drawTaskInspector(state);
  if (ImGui::CollapsingHeader("Scene and physics")) drawSceneInspector(state);
  auto other = problemsAbout(state.diagnostics, ProblemSubject::Other);
  auto evolution = problemsAbout(state.diagnostics, ProblemSubject::Evolution);
  other.insert(other.end(), evolution.begin(), evolution.end());
  if (!other.empty() && ImGui::CollapsingHeader("Other problems", ImGuiTreeNodeFlags_DefaultOpen)) gui::problemList(other);
  ImGui::PopItemWidth();
}

}  // namespace gac::editor
