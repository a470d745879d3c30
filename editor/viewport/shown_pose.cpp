#include "editor/viewport/shown_pose.hpp"

#include "editor/debug/structure_debug.hpp"
#include "editor/evolution/evolution_hooks.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

std::vector<BodyPlacement> shownPlacements(const EditorState& state) {
  std::vector<BodyPlacement> placements = evolutionPlacements(state);
  if (placements.empty() && state.debug) placements = state.debug->placements();
  return placements;
}

Structure posedStructure(const Structure& structure, const std::vector<BodyPlacement>& placements) {
  if (placements.size() != structure.bodies.size()) return structure;
  Structure posed = structure;
  for (std::size_t i = 0; i < posed.bodies.size(); ++i) {
    posed.bodies[i].position = placements[i].position;
    posed.bodies[i].orientation = angleAxisFromQuat(placements[i].orientation);
  }
  for (HingeJoint& hinge : posed.hinges) {
    auto carrier = structure.findBody(hinge.body0);
    if (!carrier) carrier = structure.findBody(hinge.body1);
    if (!carrier) continue;
    const Body& before = structure.bodies[*carrier];
    // The body's motion from the document pose to the shown one, applied to the hinge.
    const Quat turn = placements[*carrier].orientation * conjugate(quatFromAngleAxis(before.orientation));
    hinge.anchor = placements[*carrier].position + rotate(turn, hinge.anchor - before.position);
    hinge.axis = rotate(turn, hinge.axis);
  }
  return posed;
}

}  // namespace gac::editor
