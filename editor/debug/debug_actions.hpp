#pragma once
// The structure-debug commands of the menu, toolbar and keys (thesis appendix B).

#include "editor/editor_state.hpp"

namespace gac::editor {

/// Starts structure debug on the document (or stops it).
void toggleStructureDebugAction(EditorState& state);
/// F5: starts structure debug limp, or toggles ragdoll while it runs.
void ragdollAction(EditorState& state);
/// F4: saves the simulated state to the settings' save_environment_file.
void saveEnvironmentAction(EditorState& state);
/// F3: loads the settings' load_environment_file (or, if it does not exist, the file F4 wrote).
void loadEnvironmentAction(EditorState& state);
/// Advances a running session by `seconds`; stops it when the document was edited.
void updateStructureDebug(EditorState& state, double seconds);
/// Where an environment file of the document goes: next to the document, else the working folder.
std::string environmentFilePath(const EditorState& state, const std::string& file_name);

}  // namespace gac::editor
