#pragma once
// Inspector sections for goals: the pose being edited (its targets, per-axis use and
// tolerance boxes) and the task (time steps, COM and velocity goals, energy, penalties).

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The key-pose or final pose being edited, with every target.
void drawPoseInspector(EditorState& state);
/// Every field of the Task that is not a pose target.
void drawTaskInspector(EditorState& state);
/// The body a new task row (velocity goal, upright requirement) starts on: the selected
/// body, else the first. The structure must have a body.
const std::string& selectedOrFirstBodyName(const EditorState& state);

}  // namespace gac::editor
