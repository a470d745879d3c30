#pragma once
// The editor's commands, shared by the menu, the toolbar, shortcuts and scripts. Each
// edits the document, names the edit for undo and updates the selection.

#include "editor/editor_state.hpp"

namespace gac::editor {

void addBodyAction(EditorState& state, BodyShape shape);
/// Joins the first two selected bodies with a hinge (status says why not, otherwise).
void addHingeAction(EditorState& state);
void addFixedJointAction(EditorState& state);
void deleteSelectionAction(EditorState& state);
void duplicateSelectionAction(EditorState& state);
void mirrorSelectionAction(EditorState& state);
/// Points the camera at the selection (or the whole character).
void frameSelectionAction(EditorState& state);
/// Adds a key-pose at the timeline's time and makes it the pose being edited.
void addKeyPoseAction(EditorState& state);
/// Starts editing `pose` (or stops, for PoseRef{}); the timeline jumps to its time.
void selectPoseAction(EditorState& state, PoseRef pose);
/// Deletes the key-pose being edited.
void deleteActivePoseAction(EditorState& state);
/// Selects one body (or toggles it with `add`); in a pose, its target becomes the active one.
void selectBodyAction(EditorState& state, std::size_t body, bool add);
/// Selects a hinge; while structure debug runs it becomes the driven one.
void selectHingeAction(EditorState& state, std::size_t hinge);

}  // namespace gac::editor
