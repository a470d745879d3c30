#pragma once
// The window layout (ImGui's imgui.ini: panel sizes and floating windows) in the user
// config directory. ImGui's own file writing is off (it is not atomic); these read it
// at start and write it through core's atomic write whenever ImGui asks and at exit.
// Our own section, [GAC][Session], keeps the window's place and size on the screen, which
// panels are open and the Run tab's frame rate while evolving.

#include <optional>
#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The [GAC][Session] section's values between imgui.ini and the editor.
struct SessionSettings {
  EditorState* state = nullptr;     // panels and frame rate are read into it and written from it
  std::optional<PixelRect> window;  // read: where the last session left the window; written: where it is
};

/// Registers [GAC][Session] with the current ImGui context; call before loadIniSettings.
/// `session` must outlive the context.
void registerSessionSettings(SessionSettings& session);
/// The section as imgui.ini holds it (the main loop compares it to notice a change).
std::string sessionText(const SessionSettings& session);
/// Loads `path` into the current ImGui context if it exists; call before the first frame.
void loadIniSettings(const std::string& path);
/// Writes the layout to `path` when ImGui says it changed, or always when `force`
/// (at exit); "" otherwise, or what went wrong.
std::string saveIniSettingsIfWanted(const std::string& path, bool force);

}  // namespace gac::editor
