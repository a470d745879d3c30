#pragma once
// Turns the editor state into what the 3-D view draws: bodies in their colours (at the
// simulated poses while structure debug runs), the selection outlined, ghost copies at
// the targets of the pose being edited, tolerance boxes and the COM target.

#include <vector>

#include "editor/editor_state.hpp"
#include "editor/render/body_instances.hpp"
#include "editor/render/render_list.hpp"

namespace gac::editor {

/// The frame's render list; `placements`, if given (one per body), override the
/// bodies' positions from the document.
RenderList buildRenderList(const EditorState& state, const std::vector<BodyPlacement>* placements = nullptr);

}  // namespace gac::editor
