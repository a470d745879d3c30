#pragma once
// Bodies as the renderer draws them: one MeshInstance per body (its shape, size and
// colour) at a given placement, and the render list of a whole pose with ground shadows.

#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/sim_frame.hpp"
#include "editor/math/view_math.hpp"
#include "editor/render/render_list.hpp"

namespace gac::editor {

/// Where one body is drawn: its position and orientation.
struct BodyPlacement {
  Vec3 position;
  Quat orientation;
};

/// The body's shape and colour at `position` and `orientation`.
MeshInstance bodyInstance(const Body& body, Vec3 position, Quat orientation);
/// The radius of the body's contact shadow on the ground.
double bodyShadowRadius(const Body& body);
/// Every body at its placement in `frame` (Structure order), with shadows; ground and grid shown.
RenderList animationFrameRenderList(const Structure& structure, const sim::SimFrame& frame, bool show_ground);
/// The placement of every body in `frame`.
std::vector<BodyPlacement> framePlacements(const sim::SimFrame& frame);

}  // namespace gac::editor
