// The status bar: the last message, the document's problem count, selection and file.

#include <imgui.h>

#include <algorithm>

#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {
constexpr double kStatusSeconds = 6.0;  // how long a message stays
}

void drawStatusBar(EditorState& state) {
  std::size_t errors = state.diagnostics.errorCount();
  std::size_t warnings = state.diagnostics.items().size() - errors;
  if (errors > 0) ImGui::TextColored(ImVec4(0.95f, 0.42f, 0.38f, 1), "%zu problem%s", errors, errors == 1 ? "" : "s");
  else ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.5f, 1), "Valid");
  if (warnings > 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.35f, 1), "%zu warning%s", warnings, warnings == 1 ? "" : "s");
  }
  if (errors > 0 && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state.diagnostics.toString().c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  const Structure& structure = state.project.structure;
  ImGui::Text("%zu bodies, %zu hinges, %zu fixed", structure.bodies.size(), structure.hinges.size(),
              structure.fixed_joints.size());
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  std::string file = state.document_path.empty() ? "untitled" : state.document_path;
  if (state.dirty()) file += " (modified)";
  float file_x = std::max(ImGui::GetCursorPosX() + 20.0f, ImGui::GetWindowWidth() - ImGui::CalcTextSize(file.c_str()).x - 12.0f);
  if (state.time_seconds - state.status_message_time < kStatusSeconds) {
    // A long message is cut off short of the file name instead of running over it.
    ImVec2 start = ImGui::GetCursorScreenPos();
    float window_x = ImGui::GetWindowPos().x;
    ImGui::PushClipRect(start, ImVec2(window_x + file_x - 16.0f, start.y + ImGui::GetTextLineHeight()), true);
    ImGui::TextUnformatted(state.status_message.c_str());
    ImGui::PopClipRect();
  }
  ImGui::SameLine(file_x);
  ImGui::TextDisabled("%s", file.c_str());
}

}  // namespace gac::editor
