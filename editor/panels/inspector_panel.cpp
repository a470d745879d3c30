// The inspector: every field of what is selected (body, hinge, fixed joint, or the
// pose being edited), then the task's goals and the scene. Problems are listed in a box
// of fixed height at the bottom (the selection's first), and the fields they concern are
// drawn in red: nothing moves when a problem appears.

#include <imgui.h>

#include <algorithm>

#include "editor/edit/structure_edits.hpp"
#include "editor/editor_actions.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/goal_inspector.hpp"
#include "editor/panels/walking_inspector.hpp"
#include "editor/panels/panels.hpp"
#include "editor/validation_view.hpp"

namespace gac::editor {

namespace {

constexpr double kMinSize = 0.001;   // m: the smallest half-extent or radius a field accepts
constexpr double kMinMass = 0.001;   // kg: of a body that moves (a static one may weigh nothing)
const ImVec4 kErrorText(0.95f, 0.42f, 0.38f, 1.0f);
const ImVec4 kWarningText(0.95f, 0.8f, 0.35f, 1.0f);

/// Draws the fields made while it lives in red (yellow for a warning) when a problem
/// concerns `path`; the colour never moves them.
class ProblemMark {
 public:
  ProblemMark(const EditorState& state, const std::string& path) {
    const std::optional<Severity> severity = problemSeverityAt(state.diagnostics, path);
    on_ = severity.has_value();
    if (on_) ImGui::PushStyleColor(ImGuiCol_Text, *severity == Severity::Error ? kErrorText : kWarningText);
  }
  ~ProblemMark() {
    if (on_) ImGui::PopStyleColor();
  }
  ProblemMark(const ProblemMark&) = delete;
  ProblemMark& operator=(const ProblemMark&) = delete;

 private:
  bool on_ = false;
};

void drawBodyInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  Body& body = project.structure.bodies[index];
  const std::string path = "/structure/bodies/" + std::to_string(index);
  ImGui::TextDisabled("Body %zu", index + 1);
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
  {
    ProblemMark mark(state, path + "/position");
    if (gui::editVec3("Position (m)", b.position)) state.noteEdit("Move " + b.name);
  }
  {
    ProblemMark mark(state, path + "/orientation");
    if (gui::editDouble("Angle (deg)", b.orientation.angle_deg, 0.5f, -360.0, 360.0, "%.1f")) state.noteEdit("Rotate " + b.name);
    if (gui::editVec3("Axis", b.orientation.axis)) state.noteEdit("Rotate " + b.name);
  }
  // Sizes and masses that can never work are not accepted, typed or dragged.
  if (b.shape == BodyShape::Box) {
    ProblemMark mark(state, path + "/half_extents");
    if (gui::editVec3InRange("Half-extents (m)", b.half_extents, kMinSize, 1000.0, 0.005f)) resized("Resize ");
  } else {
    ProblemMark mark(state, path + "/radius");
    if (gui::editDouble("Radius (m)", b.radius, 0.005f, kMinSize, 1000.0)) resized("Resize ");
  }
  gui::checkbox("Resize about the centre", &state.resize_about_centre);
  gui::helpMarker("Off: resizing a body that stands on the ground (here or with the R gizmo) keeps its bottom "
                  "on the ground. On: the centre stays where it is, and the body may sink into the ground.");
  {
    ProblemMark mark(state, path + "/mass");
    if (gui::editDouble("Mass (kg)", b.mass, 0.05f, b.is_static ? 0.0 : kMinMass, 1e6)) state.noteEdit("Change mass");
  }
  if (gui::editVec3("COM offset (m)", b.com_offset)) state.noteEdit("Change COM offset");
  if (ImGui::Checkbox("Static (never moves)", &b.is_static)) {
    if (!b.is_static) b.mass = std::max(b.mass, kMinMass);
    state.noteEdit("Toggle static");
  }
  auto& weights = project.task.energy_weights;
  double weight = weights.count(b.name) ? weights.at(b.name) : 1.0;
  if (gui::editDouble("Energy weight", weight, 0.01f, 0.0, 1000.0)) {
    weights[b.name] = weight;
    state.noteEdit("Change energy weight");
  }
  gui::helpMarker("How much this body's kinetic energy counts when \"Minimise energy\" is on (Task and goals).");
}

void drawHingeInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  HingeJoint& hinge = project.structure.hinges[index];
  const std::string path = "/structure/hinges/" + std::to_string(index);
  ImGui::TextDisabled("Hinge joint %zu", index + 1);
  std::string name = hinge.name;
  if (gui::editText("Name", name)) {
    if (renameHinge(project, index, name)) state.noteEdit("Rename hinge");
    else state.setStatus(name.empty() ? "A joint needs a name" : "The name \"" + name + "\" is taken");
  }
  HingeJoint& h = project.structure.hinges[index];
  // The axis first: it decides how the joint moves, and a new hinge is pitch until told otherwise.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Turns about");
  const Vec3 unit = normalised(h.axis);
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
  {
    ProblemMark mark(state, path + "/axis");
    if (gui::editVec3("Axis", h.axis)) state.noteEdit("Change hinge axis");
  }
  {
    ProblemMark mark(state, path + "/anchor");
    if (gui::editVec3("Anchor (m)", h.anchor)) state.noteEdit("Move hinge anchor");
  }
  {
    ProblemMark mark(state, path + "/body0");
    if (gui::editBodyReference("Body 0 (parent)", h.body0, project.structure, false)) state.noteEdit("Change hinge bodies");
  }
  {
    ProblemMark mark(state, path + "/body1");
    if (gui::editBodyReference("Body 1 (child)", h.body1, project.structure, false)) state.noteEdit("Change hinge bodies");
  }
  {
    ProblemMark mark(state, path + "/limit_low_deg");  // low above high is reported here: both rows go red
    if (gui::editDouble("Low limit (deg)", h.limit_low_deg, 0.5f, -180.0, 180.0, "%.1f")) state.noteEdit("Change limits");
    if (gui::editDouble("High limit (deg)", h.limit_high_deg, 0.5f, -180.0, 180.0, "%.1f")) state.noteEdit("Change limits");
  }
  // Always one line, so that the fields below stay where they are.
  if (!h.isLimited()) ImGui::TextDisabled("Equal limits: the hinge turns freely");
  else if (h.limit_low_deg > h.limit_high_deg) ImGui::TextColored(kErrorText, "The low limit must not be above the high one");
  else ImGui::TextDisabled("It may turn %.1f deg (body 1 relative to body 0)", h.limit_high_deg - h.limit_low_deg);
  {
    ProblemMark mark(state, path + "/max_force");
    if (gui::editDouble("Max torque (N m)", h.max_force, 0.5f, 0.001, 1e6, "%.1f")) state.noteEdit("Change max torque");
  }
  auto& controlled = project.task.controlled_joints;
  bool is_controlled = std::find(controlled.begin(), controlled.end(), h.name) != controlled.end();
  if (ImGui::Checkbox("Controlled by the GA", &is_controlled)) {
    if (is_controlled) controlled.push_back(h.name);
    else std::erase(controlled, h.name);
    state.noteEdit("Toggle controlled joint");
  }
  gui::helpMarker("The genetic algorithm drives a controlled hinge's motor with a sinusoid per time step. The "
                  "others hold their start angle (or swing freely: Scene and physics, Uncontrolled joints).");
}

void drawFixedJointInspector(EditorState& state, std::size_t index) {
  Project& project = state.project;
  FixedJoint& joint = project.structure.fixed_joints[index];
  ImGui::TextDisabled("Fixed joint %zu", index + 1);
  if (gui::editText("Name", joint.name)) state.noteEdit("Rename fixed joint");
  if (gui::editBodyReference("Body 0", joint.body0, project.structure, false)) state.noteEdit("Change fixed joint");
  if (gui::editBodyReference("Body 1", joint.body1, project.structure, false)) state.noteEdit("Change fixed joint");
}

void drawSceneInspector(EditorState& state) {
  Scene& scene = state.project.scene;
  bool changed = gui::editVec3("Gravity (m/s^2)", scene.gravity, 0.05f);
  changed |= ImGui::Checkbox("Ground plane", &scene.has_ground);
  gui::helpMarker("A static floor at y = 0 that the character stands and walks on.");
  changed |= gui::editDouble("Static friction", scene.ground_static_friction, 0.01f, 0.0, 10.0);
  changed |= gui::editDouble("Dynamic friction", scene.ground_dynamic_friction, 0.01f, 0.0, 10.0);
  changed |= gui::editDouble("Restitution", scene.ground_restitution, 0.01f, 0.0, 1.0);
  gui::helpMarker("How much a body bounces off the ground: 0 not at all, 1 fully.");
  changed |= gui::editDouble("Physics step (s)", scene.physics_step, 0.0001f, 1e-5, 0.1, "%.5f");
  changed |= gui::editDouble("Control interval (s)", scene.control_interval, 0.001f, 1e-4, 1.0, "%.4f");
  gui::helpMarker("How often the motors get a new target velocity from the evolved sinusoids.");
  changed |= gui::editInt("Solver iterations", scene.solver_iterations, 1, 1000);
  ImGui::TextUnformatted("Robust valuation");
  gui::helpMarker(
      "Each genome is also simulated at these physics steps, and its fitness is the mean over all "
      "of them: the evolution then prefers motions whose outcome does not hang on one step's chain "
      "of contacts. Each step costs one more simulation per genome. The animation you see is the "
      "physics step's.");
  gui::NumberListStyle robust{"Robust step", " (s)", "Add robust step", 0.0001f, 1e-5, kMaxPhysicsStep, "%.5f"};
  robust.max_count = kMaxRobustSteps;
  changed |= gui::editNumberList(scene.robust_steps, robust, scene.physics_step * 1.2) != gui::ListEdit::None;
  changed |= gui::editDouble("Playback rate (fps)", scene.playback_rate, 0.5f, 1.0, 1000.0, "%.1f");
  changed |= gui::editDouble("Blow-up speed (m/s)", scene.blow_up_speed, 1.0f, 1.0, 1e6, "%.1f");
  gui::helpMarker("A body faster than this means the physics blew up: that animation gets the worst fitness.");
  int mode = scene.uncontrolled_joints == UncontrolledJointMode::Hold ? 0 : 1;
  if (ImGui::Combo("Uncontrolled joints", &mode, "Hold their start angle\0Swing freely\0")) {
    scene.uncontrolled_joints = mode == 0 ? UncontrolledJointMode::Hold : UncontrolledJointMode::Passive;
    changed = true;
  }
  gui::helpMarker("What the hinges the genetic algorithm does not drive do: hold (a motor keeps their start "
                  "angle) or swing freely (no motor).");
  if (changed) state.noteEdit("Change scene");
}

/// Where a problem leads when clicked: the element it is about.
void selectProblemSubject(EditorState& state, const Diagnostic& problem) {
  const ProblemPlace place = placeOfProblem(problem.where.element);
  const Structure& structure = state.project.structure;
  switch (place.subject) {
    case ProblemSubject::Body:
      if (place.index < structure.bodies.size()) selectPoseAction(state, {}), state.selection.selectBody(place.index);
      break;
    case ProblemSubject::Hinge:
      if (place.index < structure.hinges.size()) selectPoseAction(state, {}), state.selection.selectHinge(place.index);
      break;
    case ProblemSubject::FixedJoint:
      if (place.index < structure.fixed_joints.size()) selectPoseAction(state, {}), state.selection.selectFixedJoint(place.index);
      break;
    case ProblemSubject::KeyPose:
      if (place.index < state.project.task.key_poses.size()) selectPoseAction(state, {PoseRef::Kind::KeyPose, place.index});
      break;
    case ProblemSubject::PositionGoal:
    case ProblemSubject::ComGoal: selectPoseAction(state, {PoseRef::Kind::Final, 0}); break;
    default: break;
  }
}

/// Whether the problem is about what the inspector shows now.
bool aboutSelection(const EditorState& state, const Diagnostic& problem) {
  const ProblemPlace place = placeOfProblem(problem.where.element);
  const Selection& selection = state.selection;
  if (state.active_pose.kind == PoseRef::Kind::KeyPose)
    return place == ProblemPlace{ProblemSubject::KeyPose, state.active_pose.index};
  if (state.active_pose.kind == PoseRef::Kind::Final)
    return place.subject == ProblemSubject::PositionGoal || place.subject == ProblemSubject::ComGoal;
  if (const std::size_t* body = selection.primaryBody()) return place == ProblemPlace{ProblemSubject::Body, *body};
  if (selection.kind == SelectionKind::Hinge) return place == ProblemPlace{ProblemSubject::Hinge, selection.joint};
  if (selection.kind == SelectionKind::FixedJoint) return place == ProblemPlace{ProblemSubject::FixedJoint, selection.joint};
  return false;
}

/// The document's problems in a box of fixed height at the bottom of the inspector: those
/// of the selection first, every other one after. It is always there, so that a problem
/// appearing never moves a field under the mouse.
void drawProblemBox(EditorState& state, float height) {
  const auto& items = state.diagnostics.items();
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.10f, 0.11f, 0.13f, 1.0f));
  ImGui::BeginChild("##problems", ImVec2(0, height), true);
  gui::recordRect("Problems box", ImGui::GetWindowPos(),
                  ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x, ImGui::GetWindowPos().y + height));
  const std::size_t errors = state.diagnostics.errorCount();
  if (items.empty()) {
    ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.5f, 1), "No problems");
  } else {
    const std::size_t warnings = items.size() - errors;
    std::string counts = errors > 0 ? std::to_string(errors) + (errors == 1 ? " problem" : " problems") : "";
    if (warnings > 0) counts += (counts.empty() ? "" : ", ") + std::to_string(warnings) + (warnings == 1 ? " warning" : " warnings");
    ImGui::TextDisabled("%s", counts.c_str());
    gui::helpMarker("The selection's come first. Click one to select what it is about.");
  }
  ImGui::PushTextWrapPos(0.0f);
  for (bool selected_first : {true, false})
    for (const Diagnostic& problem : items) {
      if (aboutSelection(state, problem) != selected_first) continue;
      const bool error = problem.severity == Severity::Error;
      ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorText : kWarningText);
      ImGui::TextUnformatted(((error ? "" : "Warning: ") + problem.message).c_str());
      ImGui::PopStyleColor();
      if (ImGui::IsItemHovered()) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
      if (ImGui::IsItemClicked()) selectProblemSubject(state, problem);
    }
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

}  // namespace

void drawInspectorPanel(EditorState& state) {
  const float box_height = ImGui::GetTextLineHeightWithSpacing() * 6.0f + ImGui::GetStyle().WindowPadding.y * 2.0f;
  ImGui::BeginChild("##fields", ImVec2(0, -(box_height + ImGui::GetStyle().ItemSpacing.y)), false);
  ImGui::PushItemWidth(-160.0f);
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
  const bool task_open = ImGui::CollapsingHeader("Task and goals");
  gui::recordLastItem("Task and goals");
  if (task_open) drawTaskInspector(state);
  const bool controller_open = ImGui::CollapsingHeader("Controller");
  gui::recordLastItem("Controller");
  if (controller_open) drawControllerInspector(state);
  const bool fall_check_open = ImGui::CollapsingHeader("Fall check");
  gui::recordLastItem("Fall check");
  if (fall_check_open) drawFallCheckInspector(state);
  const bool scene_open = ImGui::CollapsingHeader("Scene and physics");
  gui::recordLastItem("Scene and physics");
  if (scene_open) drawSceneInspector(state);
  ImGui::PopItemWidth();
  ImGui::EndChild();
  drawProblemBox(state, box_height);
}

}  // namespace gac::editor
