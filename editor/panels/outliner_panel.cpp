// The outliner: every body, joint and pose of the document; click to select,
// Ctrl+click to add a body to the selection. A red mark flags elements with problems.

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "editor/editor_actions.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/panels.hpp"
#include "editor/validation_view.hpp"

namespace gac::editor {

namespace {

const ImVec4 kProblemColour(0.95f, 0.38f, 0.35f, 1.0f);
const ImVec4 kWarningColour(0.95f, 0.8f, 0.35f, 1.0f);

/// A red "(!)" (yellow when there are only warnings) with the problems as tooltip, when there are any.
void problemMark(const std::vector<const Diagnostic*>& problems) {
  if (problems.empty()) return;
  const bool error = std::any_of(problems.begin(), problems.end(),
                                 [](const Diagnostic* problem) { return problem->severity == Severity::Error; });
  ImGui::SameLine();
  ImGui::TextColored(error ? kProblemColour : kWarningColour, "(!)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (const Diagnostic* problem : problems) ImGui::TextUnformatted(problem->message.c_str());
    ImGui::EndTooltip();
  }
}

/// An open-by-default section header, recorded under its visible text ("Poses (2)").
bool collapsingHeader(const char* header) {
  const bool open = ImGui::CollapsingHeader(header, ImGuiTreeNodeFlags_DefaultOpen);
  gui::recordLastItem(header);
  return open;
}

void colourSwatch(const Colour& colour) {
  ImVec2 p = ImGui::GetCursorScreenPos();
  float size = ImGui::GetTextLineHeight() * 0.7f;
  float pad = (ImGui::GetTextLineHeight() - size) * 0.5f;
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + pad + 2), ImVec2(p.x + size, p.y + pad + size + 2),
                                            ImGui::ColorConvertFloat4ToU32(ImVec4(colour.r, colour.g, colour.b, 1)), 2.0f);
  ImGui::Dummy(ImVec2(size, ImGui::GetTextLineHeight()));
  ImGui::SameLine();
}

}  // namespace

void drawOutlinerPanel(EditorState& state) {
  Structure& structure = state.project.structure;
  const Diagnostics& diagnostics = state.diagnostics;
  ImGuiIO& io = ImGui::GetIO();
  char header[64];

  std::snprintf(header, sizeof header, "Bodies (%zu)###Bodies", structure.bodies.size());
  if (collapsingHeader(header)) {
    for (std::size_t i = 0; i < structure.bodies.size(); ++i) {
      const Body& body = structure.bodies[i];
      ImGui::PushID(static_cast<int>(i));
      colourSwatch(body.colour);
      std::string label = body.name + "##body";
      if (gui::selectable(label.c_str(), state.selection.hasBody(i))) selectBodyAction(state, i, io.KeyCtrl || io.KeyShift);
      problemMark(problemsAbout(diagnostics, ProblemSubject::Body, i));
      ImGui::PopID();
    }
    if (structure.bodies.empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextDisabled("No bodies yet: Add box / Add sphere");
      ImGui::PopTextWrapPos();
    }
  }
  std::snprintf(header, sizeof header, "Joints (%zu)###Joints", structure.hinges.size() + structure.fixed_joints.size());
  if (collapsingHeader(header)) {
    for (std::size_t i = 0; i < structure.hinges.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      std::string label = structure.hinges[i].name + "##hinge";
      bool selected = state.selection.kind == SelectionKind::Hinge && state.selection.joint == i;
      if (gui::selectable(label.c_str(), selected)) selectHingeAction(state, i);
      ImGui::SameLine();
      ImGui::TextDisabled("hinge");
      problemMark(problemsAbout(diagnostics, ProblemSubject::Hinge, i));
      ImGui::PopID();
    }
    for (std::size_t i = 0; i < structure.fixed_joints.size(); ++i) {
      ImGui::PushID(static_cast<int>(1000000 + i));
      const FixedJoint& joint = structure.fixed_joints[i];
      std::string label = (joint.name.empty() ? joint.body0 + " + " + joint.body1 : joint.name) + "##fixed";
      bool selected = state.selection.kind == SelectionKind::FixedJoint && state.selection.joint == i;
      if (gui::selectable(label.c_str(), selected)) state.selection.selectFixedJoint(i);
      ImGui::SameLine();
      ImGui::TextDisabled("fixed");
      problemMark(problemsAbout(diagnostics, ProblemSubject::FixedJoint, i));
      ImGui::PopID();
    }
  }
  Task& task = state.project.task;
  // Every entry listed: the start pose, the key-poses and the final pose.
  std::snprintf(header, sizeof header, "Poses (%zu)###Poses", task.key_poses.size() + 2);
  if (collapsingHeader(header)) {
    if (gui::selectable("Start pose", !state.active_pose.active())) selectPoseAction(state, {});
    for (std::size_t i = 0; i < task.key_poses.size(); ++i) {
      char label[400];  // room for any double, so the label is never cut
      std::snprintf(label, sizeof label, "Key-pose %zu (%.2f s)##pose%zu", i + 1, task.key_poses[i].time, i);
      PoseRef pose{PoseRef::Kind::KeyPose, i};
      if (gui::selectable(label, state.active_pose == pose)) selectPoseAction(state, pose);
      problemMark(problemsAbout(diagnostics, ProblemSubject::KeyPose, i));
    }
    char label[400];
    std::snprintf(label, sizeof label, "Final pose (%.2f s)##final", task.duration());
    PoseRef final_pose{PoseRef::Kind::Final, 0};
    if (gui::selectable(label, state.active_pose == final_pose)) selectPoseAction(state, final_pose);
    auto goal_problems = problemsAbout(diagnostics, ProblemSubject::PositionGoal);
    auto com_problems = problemsAbout(diagnostics, ProblemSubject::ComGoal);
    goal_problems.insert(goal_problems.end(), com_problems.begin(), com_problems.end());
    problemMark(goal_problems);
  }
}

}  // namespace gac::editor
