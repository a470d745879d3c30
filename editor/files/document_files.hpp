#pragma once
// The editor's file commands: new, open (a .gac.json or a thesis folder), save, drops
// and the unsaved-changes prompt's actions (recent files and autosave have their own
// files here). Problems end up in state.error_message, never in a crash.

#include <string>
#include <vector>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The document a new window starts with: an empty character and the default task.
Project newProject();
/// Replaces the document with a new, untitled one.
void newDocument(EditorState& state);
/// Opens a project file or thesis folder; false (with state.error_message) if it cannot be read.
bool openDocument(EditorState& state, const std::string& path);
/// Writes the document as JSON to `path` (".gac.json" is appended if missing); false on failure.
bool saveDocument(EditorState& state, const std::string& path);
/// New / Open / Quit, after asking about unsaved changes when the document is dirty.
void requestDocumentAction(EditorState& state, PendingDocumentAction action);
/// Carries out an action the prompt let through.
void performDocumentAction(EditorState& state, const PendingDocumentAction& action);
/// Files dropped on the window (or by a script's `drop`): opens the first, after the
/// unsaved-changes prompt if needed.
void openDroppedPaths(EditorState& state, const std::vector<std::string>& paths);
/// Save: to the document's file, or opens Save As for an untitled document.
void saveOrAskForPath(EditorState& state);
/// Opens the file dialog for `purpose`, starting in the document's folder.
void openFileDialog(EditorState& state, FileDialogState::Purpose purpose);
/// The title bar text: "name* - GAC Editor".
std::string windowTitle(const EditorState& state);

}  // namespace gac::editor
