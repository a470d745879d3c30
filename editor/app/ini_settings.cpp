#include "editor/app/ini_settings.hpp"

#include <imgui.h>

#include <filesystem>

#include "core/io/atomic_write.hpp"

namespace gac::editor {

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
