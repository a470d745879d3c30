#pragma once
// The editor's file commands: new, open (a .gac.json or a thesis folder), save, recent
// files and autosave. Problems end up in state.error_message, never in a crash.

#include <string>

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
/// Where the document's autosave goes: NAME.autosave.gac.json next to it, or
/// untitled.autosave.gac.json in the user directory; "" when neither is known.
std::string autosavePath(const EditorState& state);
/// Writes the autosave if the document is dirty and the interval has passed.
void autosaveIfDue(EditorState& state);
/// Puts `path` first in the recent files (at most ten) and stores the list.
void rememberRecentFile(EditorState& state, const std::string& path);
/// Reads the recent files of the user directory into the state.
void loadRecentFiles(EditorState& state);
/// New / Open / Quit, after asking about unsaved changes when the document is dirty
/// (scripted runs never ask).
void requestDocumentAction(EditorState& state, PendingDocumentAction action);
/// Carries out an action the prompt let through.
void performDocumentAction(EditorState& state, const PendingDocumentAction& action);
/// Save: to the document's file, or opens Save As for an untitled document.
void saveOrAskForPath(EditorState& state);
/// Opens the file dialog for `purpose`, starting in the document's folder.
void openFileDialog(EditorState& state, FileDialogState::Purpose purpose);
/// The title bar text: "name* - GAC Editor".
std::string windowTitle(const EditorState& state);

}  // namespace gac::editor
