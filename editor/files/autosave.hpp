#pragma once
// Autosave and crash recovery. A modified document is written every autosave_interval
// seconds (atomically) to a recovery file in CONFIG_DIR/recovery/, never over the user's
// file. Opening a document whose recovery file is newer than it offers to recover; a save
// or a normal close removes the recovery file.

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The document's recovery file: CONFIG_DIR/recovery/NAME-HASH.gac.json (HASH of its
/// absolute path) or CONFIG_DIR/recovery/untitled.gac.json; "" without a config directory.
std::string recoveryPath(const EditorState& state);
/// Writes the recovery file if the document is modified and the interval has passed.
void autosaveIfDue(EditorState& state);
/// After an open (or at start for the untitled document): offers the recovery file if it
/// is newer than the document's file.
void offerRecoveryIfNewer(EditorState& state);
/// Replaces the document's content by the offered recovery file, as one undoable edit
/// (the document stays modified until saved); false with state.error_message if unreadable.
bool recoverOfferedAutosave(EditorState& state);
/// Deletes the offered recovery file (the user does not want it).
void discardOfferedAutosave(EditorState& state);
/// Deletes the current document's recovery file (after a save or a normal close).
void removeRecoveryFile(const EditorState& state);

}  // namespace gac::editor
