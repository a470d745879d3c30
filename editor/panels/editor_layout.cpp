// Fixed panels around the viewport: toolbar on top, outliner left, inspector right,
// timeline and status bar at the bottom (Dear ImGui 1.86 has no docking).

#include <imgui.h>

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

/// Opens a fixed panel window at the given rectangle.
bool beginPanel(const char* name, ImVec2 position, ImVec2 size, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(size);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                           ImGuiWindowFlags_NoBringToFrontOnFocus | extra;
  return ImGui::Begin(name, nullptr, flags);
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
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 6));
    if (beginPanel("##Toolbar", ImVec2(0, top), ImVec2(width, kToolbarHeight),
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
      drawToolbarPanel(state);
    ImGui::End();
    ImGui::PopStyleVar();
    top += kToolbarHeight;
  }
  float left = state.show_outliner ? kOutlinerWidth : 0.0f;
  float right = state.show_evolution  ? std::min(kEvolutionWidth, width * 0.45f)
                : state.show_inspector ? std::min(kInspectorWidth, width * 0.4f)
                                       : 0.0f;
  float timeline = state.show_timeline ? kTimelineHeight : 0.0f;

  if (state.show_outliner) {
    if (beginPanel("Outliner", ImVec2(0, top), ImVec2(left, bottom - top))) drawOutlinerPanel(state);
    ImGui::End();
  }
  if (state.show_evolution) {
    if (beginPanel("Evolution", ImVec2(width - right, top), ImVec2(right, bottom - top))) drawEvolutionPanel(state);
    ImGui::End();
  } else if (state.show_inspector) {
    if (beginPanel("Inspector", ImVec2(width - right, top), ImVec2(right, bottom - top))) drawInspectorPanel(state);
    ImGui::End();
  }
  if (state.show_timeline) {
    if (beginPanel("Timeline", ImVec2(left, bottom - timeline), ImVec2(width - left - right, timeline),
                   ImGuiWindowFlags_NoScrollbar))
      drawTimelinePanel(state);
    ImGui::End();
  }
  if (state.show_status_bar) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    if (beginPanel("##Status", ImVec2(0, bottom), ImVec2(width, kStatusHeight),
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
      drawStatusBar(state);
    ImGui::End();
    ImGui::PopStyleVar();
  }
  state.viewport_rect = {left, top, std::max(1.0f, width - left - right), std::max(1.0f, bottom - timeline - top)};
  drawViewportPanel(state);
  drawStructureDebugOverlay(state);
  drawDialogs(state);
}

}  // namespace gac::editor
