#include "editor/app/ini_settings.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/io/atomic_write.hpp"

namespace gac::editor {

namespace {

/// The panel flags [GAC][Session] keeps, by their key in the file.
struct PanelFlag {
  const char* key;
  bool EditorState::*flag;
};
constexpr PanelFlag kPanelFlags[] = {
    {"Toolbar", &EditorState::show_toolbar},       {"Outliner", &EditorState::show_outliner},
    {"Inspector", &EditorState::show_inspector},   {"Timeline", &EditorState::show_timeline},
    {"StatusBar", &EditorState::show_status_bar},  {"Evolution", &EditorState::show_evolution},
    {"Grid", &EditorState::show_grid},             {"Joints", &EditorState::show_joints},
    {"Goals", &EditorState::show_goals},           {"CentreOfMass", &EditorState::show_com},
};

void* openSession(ImGuiContext*, ImGuiSettingsHandler* handler, const char* name) {
  return std::strcmp(name, "Session") == 0 ? handler->UserData : nullptr;
}

void readSessionLine(ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
  auto& session = *static_cast<SessionSettings*>(entry);
  int x = 0, y = 0, width = 0, height = 0, value = 0;
  if (std::sscanf(line, "Window=%d,%d,%d,%d", &x, &y, &width, &height) == 4 && width >= 320 && height >= 240) {
    session.window = PixelRect{static_cast<double>(x), static_cast<double>(y), static_cast<double>(width),
                               static_cast<double>(height)};
    return;
  }
  if (std::sscanf(line, "EvolvingFrameRate=%d", &value) == 1) {
    for (int rate : kEvolvingFrameRates)
      if (rate == value) session.state->evolving_frame_rate = value;
    return;
  }
  for (const PanelFlag& panel : kPanelFlags) {
    const std::size_t length = std::strlen(panel.key);
    if (std::strncmp(line, panel.key, length) == 0 && line[length] == '=' && (line[length + 1] == '0' || line[length + 1] == '1'))
      session.state->*panel.flag = line[length + 1] == '1';
  }
}

void writeSession(ImGuiContext*, ImGuiSettingsHandler* handler, ImGuiTextBuffer* out) {
  const std::string text = sessionText(*static_cast<const SessionSettings*>(handler->UserData));
  out->append(text.data(), text.data() + text.size());
}

}  // namespace

std::string sessionText(const SessionSettings& session) {
  std::string text = "[GAC][Session]\n";
  char line[96];
  if (session.window) {
    std::snprintf(line, sizeof line, "Window=%d,%d,%d,%d\n", static_cast<int>(session.window->x),
                  static_cast<int>(session.window->y), static_cast<int>(session.window->width),
                  static_cast<int>(session.window->height));
    text += line;
  }
  for (const PanelFlag& panel : kPanelFlags) text += std::string(panel.key) + "=" + (session.state->*panel.flag ? "1\n" : "0\n");
  return text + "EvolvingFrameRate=" + std::to_string(session.state->evolving_frame_rate) + "\n\n";
}

void registerSessionSettings(SessionSettings& session) {
  ImGuiSettingsHandler handler;
  handler.TypeName = "GAC";
  handler.TypeHash = ImHashStr("GAC");
  handler.ReadOpenFn = openSession;
  handler.ReadLineFn = readSessionLine;
  handler.WriteAllFn = writeSession;
  handler.UserData = &session;
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(handler);
}

void loadIniSettings(const std::string& path) {
  std::error_code error;
  if (path.empty() || !std::filesystem::is_regular_file(path, error)) return;
  Result<std::string> text = io::readTextFile(path);
  if (text) ImGui::LoadIniSettingsFromMemory(text.value().data(), text.value().size());
}

std::string saveIniSettingsIfWanted(const std::string& path, bool force) {
  ImGuiIO& io = ImGui::GetIO();
  if (path.empty() || !(force || io.WantSaveIniSettings)) return {};
  io.WantSaveIniSettings = false;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  std::error_code ignored;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
  Diagnostics problems = io::writeFileAtomically(path, std::string_view(text, size));
  return problems.hasErrors() ? problems.toString() : std::string();
}

}  // namespace gac::editor
