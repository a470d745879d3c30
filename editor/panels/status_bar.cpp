// The status bar: the last message, the document's problem count, selection and file.

#include <imgui.h>

#include <algorithm>
#include <string>

#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {

constexpr double kStatusSeconds = 6.0;  // how long a message stays

/// `text` cut (with "...") to fit in `width` pixels.
std::string fitted(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  auto fits = [&](std::size_t length) { return ImGui::CalcTextSize((text.substr(0, length) + "...").c_str()).x <= width; };
  std::size_t low = 0, high = text.size();  // fits(low), and nothing longer than high does
  while (low + 1 < high) {
    const std::size_t middle = (low + high) / 2;
    (fits(middle) ? low : high) = middle;
  }
  while (low > 0 && (static_cast<unsigned char>(text[low]) & 0xC0) == 0x80) --low;  // whole UTF-8 characters
  return text.substr(0, low) + "...";
}

/// "1 body", "2 bodies".
std::string counted(std::size_t count, const char* one, const char* many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

/// The first error (else warning) of the document, or null when it has none.
const Diagnostic* firstProblem(const Diagnostics& diagnostics) {
  const Diagnostic* first = nullptr;
  for (const Diagnostic& diagnostic : diagnostics.items()) {
    if (diagnostic.severity == Severity::Error) return &diagnostic;
    if (!first) first = &diagnostic;
  }
  return first;
}

}  // namespace

void drawStatusBar(EditorState& state) {
  const ImVec4 red(0.95f, 0.42f, 0.38f, 1), yellow(0.95f, 0.8f, 0.35f, 1);
  std::size_t errors = state.diagnostics.errorCount();
  std::size_t warnings = state.diagnostics.items().size() - errors;
  // The first problem itself after its count (errors first), so that a warning is never
  // read as "Valid"; the hover lists them all.
  const Diagnostic* first = firstProblem(state.diagnostics);
  const float problem_room = ImGui::GetWindowWidth() * 0.42f;
  ImGui::BeginGroup();
  if (errors > 0) {
    ImGui::TextColored(red, "%s", fitted(counted(errors, "problem", "problems") + ": " + first->message, problem_room).c_str());
    if (warnings > 0) {
      ImGui::SameLine();
      ImGui::TextColored(yellow, "+ %s", counted(warnings, "warning", "warnings").c_str());
    }
  } else if (warnings > 0) {
    ImGui::TextColored(yellow, "%s", fitted(counted(warnings, "warning", "warnings") + ": " + first->message, problem_room).c_str());
  } else {
    ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.5f, 1), "Valid");
  }
  ImGui::EndGroup();
  if ((errors > 0 || warnings > 0) && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state.diagnostics.toString().c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  const Structure& structure = state.project.structure;
  ImGui::Text("%s, %s, %zu fixed", counted(structure.bodies.size(), "body", "bodies").c_str(),
              counted(structure.hinges.size(), "hinge", "hinges").c_str(), structure.fixed_joints.size());
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  std::string file = state.document_path.empty() ? "untitled" : state.document_path;
  if (state.dirty()) file += " (modified)";
  float file_x = std::max(ImGui::GetCursorPosX() + 20.0f, ImGui::GetWindowWidth() - ImGui::CalcTextSize(file.c_str()).x - 12.0f);
  // A long message is cut short of the file name instead of running over it (and left out
  // when only a few letters of it would fit).
  const float room = file_x - 16.0f - ImGui::GetCursorPosX();
  if (state.time_seconds - state.status_message_time < kStatusSeconds && room > 80.0f)
    ImGui::TextUnformatted(fitted(state.status_message, room).c_str());
  ImGui::SameLine(file_x);
  ImGui::TextDisabled("%s", file.c_str());
}

}  // namespace gac::editor
