#include "editor/render/body_instances.hpp"

#include <algorithm>

namespace gac::editor {

MeshInstance bodyInstance(const Body& body, Vec3 position, Quat orientation) {
  MeshInstance instance;
  instance.mesh = body.shape == BodyShape::Sphere ? MeshKind::Sphere : MeshKind::Box;
  instance.position = position;
  instance.orientation = orientation;
  instance.half_size = body.shape == BodyShape::Sphere ? Vec3{body.radius, body.radius, body.radius} : body.half_extents;
  instance.colour = {body.colour.r, body.colour.g, body.colour.b, 1.0f};
  return instance;
}

double bodyShadowRadius(const Body& body) {
  return body.shape == BodyShape::Sphere ? body.radius : std::max(body.half_extents.x, body.half_extents.z);
}

std::vector<BodyPlacement> framePlacements(const sim::SimFrame& frame) {
  std::vector<BodyPlacement> placements;
  placements.reserve(frame.positions.size());
  for (std::size_t b = 0; b < frame.positions.size(); ++b) {
    placements.push_back({frame.positions[b], frame.orientations[b]});
  }
  return placements;
}

RenderList animationFrameRenderList(const Structure& structure, const sim::SimFrame& frame, bool show_ground) {
  RenderList list;
  list.show_ground = show_ground;
  list.show_grid = show_ground;
  const std::vector<BodyPlacement> placements = framePlacements(frame);
  for (std::size_t b = 0; b < structure.bodies.size() && b < placements.size(); ++b) {
    list.instances.push_back(bodyInstance(structure.bodies[b], placements[b].position, placements[b].orientation));
    list.shadows.push_back({placements[b].position, bodyShadowRadius(structure.bodies[b])});
  }
  return list;
}

}  // namespace gac::editor
