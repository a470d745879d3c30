// The structure-debug panel (thesis appendix B): in the right column while a session runs,
// out of the character's way. What runs, the driven joint and its motor, every hinge's
// angle (click one to drive it), and the keys.

#include <imgui.h>

#include <string>

#include "editor/debug/debug_actions.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/editor_actions.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/math/view_math.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {
const ImVec4 kDrivenColour(0.94f, 0.31f, 0.86f, 1.0f);  // the viewport's magenta for the driven hinge
}  // namespace

void drawStructureDebugPanel(EditorState& state) {
  if (!state.debug) return;
  StructureDebugSession& debug = *state.debug;
  ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Simulating  %.2f s", debug.time());
  ImGui::SameLine();
  ImGui::TextDisabled("%s", debug.ragdoll() ? "ragdoll: every motor off" : "motors on");
  if (gui::button("Ragdoll")) ragdollAction(state);
  ImGui::SameLine();
  if (gui::button("Reset simulation")) debug.reset();
  ImGui::SameLine();
  if (gui::button("Stop debug")) {
    toggleStructureDebugAction(state);
    return;
  }

  gui::sectionTitle("Driven joint", "3 / 4 make its motor turn faster / slower by 0.5 rad/s, 5 stops it; 1 / 2 "
                                    "drive the previous / next hinge, or click one below or in the outliner.");
  const std::string joint = debug.currentJointName();
  if (joint.empty()) {
    ImGui::TextDisabled("The character has no hinge to drive");
  } else {
    const auto& angles = debug.jointAngles();
    const double angle = angles.empty() ? 0.0 : angles[static_cast<std::size_t>(debug.currentJoint())];
    ImGui::TextColored(kDrivenColour, "%s", joint.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("angle %.1f deg", degrees(angle));
    ImGui::Text("Motor %.2f rad/s", debug.currentVelocity());
    ImGui::SameLine();
    if (gui::button("Slower")) debug.changeVelocity(-StructureDebugSession::kVelocityStep);
    ImGui::SameLine();
    if (gui::button("Faster")) debug.changeVelocity(StructureDebugSession::kVelocityStep);
    ImGui::SameLine();
    if (gui::button("Stop motor")) debug.zeroVelocity();
  }

  gui::sectionTitle("Hinges", "Each hinge's angle now (body 1 relative to body 0). Click one to drive it.");
  const auto& hinges = debug.project().structure.hinges;
  const auto& angles = debug.jointAngles();
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    const bool driven = static_cast<int>(i) == debug.currentJoint();
    // Not recorded for scripts: `click NAME` means the outliner's entry, which does the same.
    const std::string label = hinges[i].name + "##debug_joint" + std::to_string(i);
    if (driven) ImGui::PushStyleColor(ImGuiCol_Text, kDrivenColour);
    if (ImGui::Selectable(label.c_str(), driven)) selectHingeAction(state, i);
    ImGui::SameLine(ImGui::GetContentRegionMax().x - 80.0f);
    ImGui::Text("%7.1f deg", i < angles.size() ? degrees(angles[i]) : 0.0);
    if (driven) ImGui::PopStyleColor();
  }

  gui::sectionTitle("Keys");
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("F5 ragdoll on / off   1 / 2 previous / next hinge   3 / 4 faster / slower   5 stop the motor   "
                      "F4 save the environment   F3 load it as the start");
  ImGui::PopTextWrapPos();
}

}  // namespace gac::editor
