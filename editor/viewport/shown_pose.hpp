#pragma once
// The pose the viewport shows: the document's, or while an evolved animation plays or
// structure debug simulates, the bodies where that puts them. Overlays (hinge axes, limit
// arcs, fixed joints, the COM marker, the gizmo) and picking use the structure carried to
// that pose, so that they stay on the bodies the user sees.

#include <vector>

#include "core/model/structure.hpp"
#include "editor/editor_state.hpp"
#include "editor/viewport/render_list_builder.hpp"

namespace gac::editor {

/// Every body where the viewport draws it now (the evolution's playback first, then
/// structure debug); empty while the document pose is shown.
std::vector<BodyPlacement> shownPlacements(const EditorState& state);

/// `structure` with its bodies at `placements` (one per body; otherwise unchanged): each
/// hinge's anchor and axis move rigidly with its first body (body0, else body1).
Structure posedStructure(const Structure& structure, const std::vector<BodyPlacement>& placements);

}  // namespace gac::editor
