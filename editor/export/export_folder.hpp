#pragma once
// Where Export animation... opens: the folder of the last export, kept in
// CONFIG_DIR/export-folder.txt across sessions (the document's folder until then).

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// Remembers the folder of `exported_file` (and stores it when there is a config directory).
void rememberExportFolder(EditorState& state, const std::string& exported_file);
/// Reads the last export folder of the user config directory into the state.
void loadExportFolder(EditorState& state);

}  // namespace gac::editor
