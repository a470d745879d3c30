#include "editor/gui/property_widgets.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "editor/gui/widgets.hpp"

namespace gac::editor::gui {

bool editDouble(const char* label, double& value, float speed, double min, double max, const char* format) {
  return ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, min < max ? &min : nullptr,
                           min < max ? &max : nullptr, format, min < max ? ImGuiSliderFlags_AlwaysClamp : 0);
}

bool editVec3(const char* label, Vec3& value, float speed, const char* format) {
  double components[3] = {value.x, value.y, value.z};
  if (!ImGui::DragScalarN(label, ImGuiDataType_Double, components, 3, speed, nullptr, nullptr, format)) return false;
  value = {components[0], components[1], components[2]};
  return true;
}

bool editAxisFlags(const char* label, AxisFlags& flags) {
  ImGui::PushID(label);
  bool changed = ImGui::Checkbox("x", &flags.x);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("y", &flags.y);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("z", &flags.z);
  ImGui::SameLine();
  ImGui::TextUnformatted(label);
  ImGui::PopID();
  return changed;
}

bool editInt(const char* label, int& value, int min, int max) {
  return ImGui::DragInt(label, &value, 0.2f, min, max, "%d", ImGuiSliderFlags_AlwaysClamp);
}

bool editBodyReference(const char* label, std::string& body, const Structure& structure, bool allow_com) {
  bool changed = false;
  const char* shown = body.empty() ? (allow_com ? "(centre of mass)" : "(none)") : body.c_str();
  if (ImGui::BeginCombo(label, shown)) {
    if (allow_com && ImGui::Selectable("(centre of mass)", body.empty())) body.clear(), changed = true;
    for (const Body& candidate : structure.bodies)
      if (ImGui::Selectable(candidate.name.c_str(), candidate.name == body)) body = candidate.name, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

bool editText(const char* label, std::string& text) {
  bool changed = ImGui::InputText(label, &text);
  recordLastItem(label);
  return changed;
}

void problemList(const std::vector<const Diagnostic*>& problems) {
  if (problems.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.42f, 0.38f, 1.0f));
  ImGui::PushTextWrapPos(0.0f);
  for (const Diagnostic* problem : problems) {
    std::string line = (problem->severity == Severity::Warning ? "Warning: " : "Problem: ") + problem->message;
    ImGui::TextUnformatted(line.c_str());
  }
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

}  // namespace gac::editor::gui
