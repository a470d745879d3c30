#pragma once
// The inspector's "Controller" section (thesis or gait: rhythm, mirrored pairs, balance
// feedback) and its "Fall check" section (upright bodies, feet, the penalty per fallen check).

#include "editor/editor_state.hpp"

namespace gac::editor {

void drawControllerInspector(EditorState& state);
void drawFallCheckInspector(EditorState& state);

}  // namespace gac::editor
