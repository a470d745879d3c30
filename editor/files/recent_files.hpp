#pragma once
// The recent files list of File > Open Recent: most recent first, no duplicates, at most
// ten, kept in CONFIG_DIR/recent-files.txt (one absolute path a line) across sessions.

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// Puts `path` first in the recent files (at most ten, no duplicates) and stores the list.
void rememberRecentFile(EditorState& state, const std::string& path);
/// Takes `path` out of the recent files and stores the list.
void forgetRecentFile(EditorState& state, const std::string& path);
/// Empties the recent files and stores the (empty) list.
void clearRecentFiles(EditorState& state);
/// Reads the recent files of the user config directory into the state.
void loadRecentFiles(EditorState& state);
/// Opens a recent file (after the unsaved-changes prompt); a file that no longer exists
/// is taken off the list with a message saying so.
void openRecentFile(EditorState& state, const std::string& path);

}  // namespace gac::editor
