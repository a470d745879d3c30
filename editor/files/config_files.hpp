#pragma once
// The small files the editor keeps in the user's config directory (the recent files, the
// runs folder chosen per document, the last export folder): where one is, and storing one.
// Without a config directory (scripted runs without --config-dir) nothing is kept.

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The file `name` in the config directory, or "" when there is none.
std::string configFile(const EditorState& state, const std::string& name);

/// Writes `content` to `file` (a configFile) atomically, making the config directory first.
/// Losing such a file is not worth a dialog: on failure the status bar says
/// "Cannot store `what` in `file`".
void storeConfigFile(EditorState& state, const std::string& file, const std::string& content, const std::string& what);

}  // namespace gac::editor
