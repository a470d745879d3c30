#include "editor/gui/property_widgets.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // PushMultiItemsWidths, TextEx: one drag field per vector component
#include <imgui_stdlib.h>

#include "editor/gui/widgets.hpp"
#include "editor/script/widget_registry.hpp"

namespace gac::editor::gui {

bool editDouble(const char* label, double& value, float speed, double min, double max, const char* format) {
  bool changed = ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, min < max ? &min : nullptr,
                                   min < max ? &max : nullptr, format, min < max ? ImGuiSliderFlags_AlwaysClamp : 0);
  recordLastItem(label);
  return changed;
}

ListEdit editNumberList(std::vector<double>& values, const NumberListStyle& style, double added_value) {
  ListEdit edit = ListEdit::None;
  for (std::size_t i = 0; i < values.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    const std::string label = std::string(style.row_prefix) + " " + std::to_string(i + 1) + style.row_unit;
    if (editDouble(label.c_str(), values[i], style.speed, style.min, style.max, style.format)) edit = ListEdit::Changed;
    const bool removable = values.size() > style.min_count;
    if (removable) ImGui::SameLine();
    if (removable && ImGui::SmallButton("x")) {
      values.erase(values.begin() + static_cast<std::ptrdiff_t>(i));
      ImGui::PopID();
      return ListEdit::Removed;
    }
    ImGui::PopID();
  }
  if (values.size() < style.max_count) {
    const bool added = ImGui::SmallButton(style.add_label);
    recordLastItem(style.add_label);
    if (added) {
      values.push_back(added_value);
      edit = ListEdit::Added;
    }
  }
  return edit;
}

namespace {

/// Like ImGui::DragScalarN, but each component is its own item, recorded as "LABEL x" etc.
bool dragVec3(const char* label, Vec3& value, float speed, const double* min, const double* max, const char* format) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  const std::string visible = visibleLabel(label);
  double components[3] = {value.x, value.y, value.z};
  bool changed = false;
  ImGui::BeginGroup();
  ImGui::PushID(label);
  ImGui::PushMultiItemsWidths(3, ImGui::CalcItemWidth());
  for (int i = 0; i < 3; ++i) {
    ImGui::PushID(i);
    if (i > 0) ImGui::SameLine(0, g.Style.ItemInnerSpacing.x);
    changed |= ImGui::DragScalar("", ImGuiDataType_Double, &components[i], speed, min, max, format,
                                 min ? ImGuiSliderFlags_AlwaysClamp : 0);
    recordLastItem((visible + " " + "xyz"[i]).c_str());
    ImGui::PopID();
    ImGui::PopItemWidth();
  }
  ImGui::PopID();
  const char* end = ImGui::FindRenderedTextEnd(label);
  if (label != end) {
    ImGui::SameLine(0, g.Style.ItemInnerSpacing.x);
    ImGui::TextEx(label, end);
  }
  ImGui::EndGroup();
  if (changed) value = {components[0], components[1], components[2]};
  return changed;
}

}  // namespace

bool editVec3(const char* label, Vec3& value, float speed, const char* format) {
  return dragVec3(label, value, speed, nullptr, nullptr, format);
}

bool editVec3InRange(const char* label, Vec3& value, double min, double max, float speed, const char* format) {
  return dragVec3(label, value, speed, &min, &max, format);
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
  bool changed = ImGui::DragInt(label, &value, 0.2f, min, max, "%d", ImGuiSliderFlags_AlwaysClamp);
  recordLastItem(label);
  return changed;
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
