#pragma once
// What the user does with evolution results: starting a run (its directory: runs_folder.hpp),
// continuing a run, keeping the shown animation in the document,
// and opening a run directory (exporting the shown animation: editor/export/export_actions.hpp).

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// Starts evolving the open document into a new run directory in the runs folder; says why
/// not in the status bar.
void startEvolutionAction(EditorState& state);
/// Continues the workspace's run directory (after Stop, or once a run was opened).
void continueRunAction(EditorState& state);
/// Whether continueRunAction can go: a run directory with a generation file, no run going.
bool canContinueRun(EditorState& state);
/// Stores the shown individual's genome in the document (undoable, saved with it).
void keepShownAnimationAction(EditorState& state);
/// Plays the best genome of a run directory made from the open document's character and
/// task; Continue then resumes that run. False (with state.error_message) otherwise.
bool openRunAction(EditorState& state, const std::string& directory);
/// Called when a document was opened: plays its kept animation, if it has a usable one.
void playKeptAnimation(EditorState& state);

}  // namespace gac::editor
