#pragma once
// ImGui widgets that also record where they were drawn (WidgetRegistry), so that
// scripts can click them by label. Use these for every widget a user clicks by name.

#include <imgui.h>

namespace gac::editor::gui {

/// Records a custom-drawn clickable area (screen pixels) under `label`.
void recordRect(const char* label, const ImVec2& min, const ImVec2& max);
/// Records the last ImGui item under `label` in the registry set as io.UserData.
void recordLastItem(const char* label);
/// Records the current window's rectangle under `label`.
void recordLastWindow(const char* label);

bool button(const char* label, const ImVec2& size = ImVec2(0, 0));
bool menuItem(const char* label, const char* shortcut = nullptr, bool selected = false, bool enabled = true);
bool beginMenu(const char* label, bool enabled = true);
bool selectable(const char* label, bool selected, ImGuiSelectableFlags flags = 0);
bool checkbox(const char* label, bool* value);
bool radioButton(const char* label, bool active);
bool beginTabItem(const char* label);
/// A titled separator between groups of fields; with `help`, a "(?)" after the title.
void sectionTitle(const char* text, const char* help = nullptr);
/// A small "(?)" marker with a tooltip.
void helpMarker(const char* text);

}  // namespace gac::editor::gui
