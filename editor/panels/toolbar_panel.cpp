// The toolbar under the menu: building commands, gizmo mode and snapping.

#include <imgui.h>

#include "editor/debug/debug_actions.hpp"
#include "editor/editor_actions.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {

void separator() {
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
}

/// A button that looks pressed while `active`.
bool toggleButton(const char* label, bool active) {
  if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  bool pressed = gui::button(label);
  if (active) ImGui::PopStyleColor();
  return pressed;
}

}  // namespace

void drawToolbarPanel(EditorState& state) {
  if (gui::button("Add box")) addBodyAction(state, BodyShape::Box);
  ImGui::SameLine();
  if (gui::button("Add sphere")) addBodyAction(state, BodyShape::Sphere);
  ImGui::SameLine();
  bool two_bodies = state.selection.kind == SelectionKind::Bodies && state.selection.bodies.size() >= 2;
  if (!two_bodies) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.55f);
  if (gui::button("Add hinge")) addHingeAction(state);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Join the two selected bodies with a hinge (Ctrl+click to select two)");
  ImGui::SameLine();
  if (gui::button("Add fixed joint")) addFixedJointAction(state);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Weld the two selected bodies together");
  if (!two_bodies) ImGui::PopStyleVar();
  separator();
  if (toggleButton("Move", state.gizmo_mode == GizmoMode::Move)) state.gizmo_mode = GizmoMode::Move;
  ImGui::SameLine();
  if (toggleButton("Rotate", state.gizmo_mode == GizmoMode::Rotate)) state.gizmo_mode = GizmoMode::Rotate;
  ImGui::SameLine();
  if (toggleButton("Resize", state.gizmo_mode == GizmoMode::Resize)) state.gizmo_mode = GizmoMode::Resize;
  ImGui::SameLine();
  gui::checkbox("Snap", &state.snap);
  separator();
  if (gui::button("Duplicate")) duplicateSelectionAction(state);
  ImGui::SameLine();
  if (gui::button("Mirror")) mirrorSelectionAction(state);
  ImGui::SameLine();
  if (gui::button("Delete")) deleteSelectionAction(state);
  separator();
  if (gui::button("Frame")) frameSelectionAction(state);
  separator();
  if (toggleButton("Evolution", state.show_evolution)) state.show_evolution = !state.show_evolution;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the Evolution panel in place of the inspector");
  ImGui::SameLine();
  if (toggleButton("Structure debug", state.debug != nullptr)) toggleStructureDebugAction(state);
}

}  // namespace gac::editor
