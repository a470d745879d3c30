// Panels around the viewport: toolbar on top, outliner left, inspector right, timeline
// and status bar at the bottom (Dear ImGui 1.86 has no docking). The outliner, the right
// panel and the timeline can be resized along their inner edge; imgui.ini keeps the sizes.

#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: a panel's size before it is drawn

#include <algorithm>

#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {

constexpr float kToolbarHeight = 42.0f;
constexpr float kOutlinerWidth = 250.0f;
constexpr float kInspectorWidth = 370.0f;
constexpr float kEvolutionWidth = 450.0f;  // takes the inspector's place while shown
constexpr float kTimelineHeight = 150.0f;
constexpr float kStatusHeight = 26.0f;
constexpr float kMinPanelWidth = 160.0f;
constexpr float kMinTimelineHeight = 90.0f;
constexpr float kMaxPanelShare = 0.45f;  // of the window, for a side panel or the timeline

/// Opens a fixed panel window at the given rectangle.
bool beginPanel(const char* name, ImVec2 position, ImVec2 size, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(size);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                           ImGuiWindowFlags_NoBringToFrontOnFocus | extra;
  return ImGui::Begin(name, nullptr, flags);
}

/// A panel resizable between `min_size` and `max_size` (equal in the fixed direction);
/// `default_size` until the user resizes it. Returns its size this frame.
ImVec2 beginResizablePanel(const char* name, ImVec2 position, ImVec2 default_size, ImVec2 min_size, ImVec2 max_size,
                           ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(default_size, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(min_size, max_size);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus | extra;
  ImGui::Begin(name, nullptr, flags);
  return ImGui::GetWindowSize();
}

/// The panel's size as last drawn (or as imgui.ini says), else `fallback`.
ImVec2 lastPanelSize(const char* name, ImVec2 fallback) {
  const ImGuiWindow* window = ImGui::FindWindowByName(name);
  return window ? window->Size : fallback;
}

/// A bar across the window (the toolbar, the status bar): no title, no scrollbar, `padding_y`
/// pixels above and below what draw() puts in it.
void drawBar(const char* name, ImVec2 position, ImVec2 size, float padding_y, void (*draw)(EditorState&),
             EditorState& state) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, padding_y));
  if (beginPanel(name, position, size, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) draw(state);
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace

void drawEditor(EditorState& state) {
  handleShortcuts(state);
  drawMenuBar(state);
  ImGuiIO& io = ImGui::GetIO();
  float top = ImGui::GetFrameHeight();
  float width = io.DisplaySize.x, height = io.DisplaySize.y;
  float bottom = height - (state.show_status_bar ? kStatusHeight : 0.0f);

  if (state.show_toolbar) {
    drawBar("##Toolbar", ImVec2(0, top), ImVec2(width, kToolbarHeight), 6, drawToolbarPanel, state);
    top += kToolbarHeight;
  }
  float side_height = bottom - top, max_side = std::max(kMinPanelWidth, width * kMaxPanelShare);
  float left = 0.0f, right = 0.0f, timeline = 0.0f;
  if (state.show_outliner) {
    left = beginResizablePanel("Outliner", ImVec2(0, top), ImVec2(kOutlinerWidth, side_height),
                               ImVec2(kMinPanelWidth, side_height), ImVec2(max_side, side_height)).x;
    drawOutlinerPanel(state);
    ImGui::End();
  }
  // Structure debug takes the inspector's place, beside the character rather than over it.
  const char* right_panel = state.show_evolution ? "Evolution"
                            : state.debug        ? "Structure debug"
                            : state.show_inspector ? "Inspector"
                                                   : nullptr;
  if (right_panel) {
    // Anchored to the window's right edge: placed by the width it had (the user drags its left edge).
    float default_width = std::min(state.show_evolution ? kEvolutionWidth : kInspectorWidth, max_side);
    right = std::clamp(lastPanelSize(right_panel, ImVec2(default_width, 0)).x, kMinPanelWidth, max_side);
    right = beginResizablePanel(right_panel, ImVec2(width - right, top), ImVec2(default_width, side_height),
                                ImVec2(kMinPanelWidth, side_height), ImVec2(max_side, side_height)).x;
    if (state.show_evolution) drawEvolutionPanel(state);
    else if (state.debug) drawStructureDebugPanel(state);
    else drawInspectorPanel(state);
    ImGui::End();
  }
  if (state.show_timeline) {
    float timeline_width = std::max(1.0f, width - left - right);
    float max_timeline = std::max(kMinTimelineHeight, side_height * kMaxPanelShare);
    timeline = std::clamp(lastPanelSize("Timeline", ImVec2(0, kTimelineHeight)).y, kMinTimelineHeight, max_timeline);
    timeline = beginResizablePanel("Timeline", ImVec2(left, bottom - timeline), ImVec2(timeline_width, kTimelineHeight),
                                   ImVec2(timeline_width, kMinTimelineHeight), ImVec2(timeline_width, max_timeline),
                                   ImGuiWindowFlags_NoScrollbar).y;
    drawTimelinePanel(state);
    ImGui::End();
  }
  state.panel_sizes = {left, right, timeline};
  if (state.show_status_bar) {
    drawBar("##Status", ImVec2(0, bottom), ImVec2(width, kStatusHeight), 4, drawStatusBar, state);
  }
  state.viewport_rect = {left, top, std::max(1.0f, width - left - right), std::max(1.0f, bottom - timeline - top)};
  drawViewportPanel(state);
  drawDialogs(state);
}

}  // namespace gac::editor
