#pragma once
// The window layout (ImGui's imgui.ini: panel sizes and floating windows) in the user
// config directory. ImGui's own file writing is off (it is not atomic); these read it
// at start and write it through core's atomic write whenever ImGui asks and at exit.

#include <string>

namespace gac::editor {

/// Loads `path` into the current ImGui context if it exists; call before the first frame.
void loadIniSettings(const std::string& path);
/// Writes the layout to `path` when ImGui says it changed, or always when `force`
/// (at exit); "" otherwise, or what went wrong.
std::string saveIniSettingsIfWanted(const std::string& path, bool force);

}  // namespace gac::editor
