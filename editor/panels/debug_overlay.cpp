// The structure-debug box in the viewport's top-right corner: what runs and the keys.

#include <imgui.h>

#include <cmath>

#include "editor/debug/debug_actions.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/math/vec_math.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

void drawStructureDebugOverlay(EditorState& state) {
  if (!state.debug) return;
  StructureDebugSession& debug = *state.debug;
  const PixelRect& rect = state.viewport_rect;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(rect.x + rect.width - 10), static_cast<float>(rect.y + 34)),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.82f);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("Structure debug##overlay", nullptr, flags)) {
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Structure debug  %.2f s", debug.time());
    ImGui::Text("%s", debug.ragdoll() ? "Ragdoll: motors off" : "Motors on");
    std::string joint = debug.currentJointName();
    if (joint.empty()) {
      ImGui::TextDisabled("No hinge to drive");
    } else {
      double angle = debug.jointAngles().empty() ? 0.0 : debug.jointAngles()[static_cast<std::size_t>(debug.currentJoint())];
      ImGui::Text("Joint %d: %s", debug.currentJoint() + 1, joint.c_str());
      ImGui::Text("Velocity %.2f rad/s   angle %.1f deg", debug.currentVelocity(), degrees(angle));
    }
    if (gui::button("Ragdoll")) ragdollAction(state);
    ImGui::SameLine();
    if (gui::button("Reset simulation")) debug.reset();
    ImGui::SameLine();
    if (gui::button("Stop debug")) toggleStructureDebugAction(state);
    ImGui::TextDisabled("F5 ragdoll  1/2 joint  3/4/5 more/less/zero  F4/F3 save/load");
  }
  ImGui::End();
}

}  // namespace gac::editor
