#include "editor/gui/widgets.hpp"

#include <imgui_internal.h>

#include <algorithm>

#include "editor/script/widget_registry.hpp"

namespace gac::editor::gui {

void recordLastItem(const char* label) {
  auto* registry = static_cast<WidgetRegistry*>(ImGui::GetIO().UserData);
  if (!registry || !ImGui::IsItemVisible()) return;
  // Only the part inside the window's clip rectangle can be clicked.
  ImRect clip = ImGui::GetCurrentWindow()->ClipRect;
  ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  registry->record(label, std::max(min.x, clip.Min.x), std::max(min.y, clip.Min.y), std::min(max.x, clip.Max.x),
                   std::min(max.y, clip.Max.y));
}

void recordRect(const char* label, const ImVec2& min, const ImVec2& max) {
  if (auto* registry = static_cast<WidgetRegistry*>(ImGui::GetIO().UserData)) registry->record(label, min.x, min.y, max.x, max.y);
}

void recordLastWindow(const char* label) {
  const ImVec2 min = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  recordRect(label, min, ImVec2(min.x + size.x, min.y + size.y));
}

bool button(const char* label, const ImVec2& size) {
  bool pressed = ImGui::Button(label, size);
  recordLastItem(label);
  return pressed;
}

bool menuItem(const char* label, const char* shortcut, bool selected, bool enabled) {
  bool pressed = ImGui::MenuItem(label, shortcut, selected, enabled);
  recordLastItem(label);
  return pressed;
}

bool beginMenu(const char* label, bool enabled) {
  bool open = ImGui::BeginMenu(label, enabled);
  recordLastItem(label);
  return open;
}

bool selectable(const char* label, bool selected, ImGuiSelectableFlags flags) {
  bool pressed = ImGui::Selectable(label, selected, flags);
  recordLastItem(label);
  return pressed;
}

bool checkbox(const char* label, bool* value) {
  bool changed = ImGui::Checkbox(label, value);
  recordLastItem(label);
  return changed;
}

bool radioButton(const char* label, bool active) {
  bool pressed = ImGui::RadioButton(label, active);
  recordLastItem(label);
  return pressed;
}

bool beginTabItem(const char* label) {
  bool open = ImGui::BeginTabItem(label);
  recordLastItem(label);
  return open;
}

void sectionTitle(const char* text, const char* help) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.55f, 0.70f, 0.95f, 1.0f), "%s", text);
  if (help) helpMarker(help);
  ImGui::Separator();
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace gac::editor::gui
