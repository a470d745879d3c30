#include "core/model/start_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/disjoint_sets.hpp"

namespace gac {

namespace {

/// `v` turned by `angle` radians about the unit `axis` (Rodrigues' formula).
Vec3 rotated(Vec3 v, Vec3 axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1.0 - c));
}

/// Separating-axis test of two oriented boxes: the smallest overlap over the 15 candidate axes.
double boxBoxDepth(const PlacedShape& a, const PlacedShape& b) {
  const Vec3 offset = b.centre - a.centre;
  double depth = std::numeric_limits<double>::infinity();
  auto test = [&](Vec3 axis) {
    const double length = gac::length(axis);
    if (length < 1e-9) return;  // parallel edges: the face axes cover them
    axis = axis * (1.0 / length);
    depth = std::min(depth, halfExtentAlong(a, axis) + halfExtentAlong(b, axis) - std::abs(dot(offset, axis)));
  };
  for (int i = 0; i < 3; ++i) test(a.axes[i]), test(b.axes[i]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(cross(a.axes[i], b.axes[j]));
  return depth;
}

double sphereBoxDepth(const PlacedShape& sphere, const PlacedShape& box) {
  const Vec3 offset = sphere.centre - box.centre;
  double outside_squared = 0.0;
  double inside = std::numeric_limits<double>::infinity();  // distance to the nearest face when inside
  for (int i = 0; i < 3; ++i) {
    const double local = std::abs(dot(offset, box.axes[i]));
    const double extent = component(box.half_extents, i);
    if (local > extent) outside_squared += (local - extent) * (local - extent);
    inside = std::min(inside, extent - local);
  }
  if (outside_squared > 0.0) return sphere.radius - std::sqrt(outside_squared);
  return sphere.radius + inside;
}

bool usable(const Body& body) {
  if (!isFinite(body.position) || !isFinite(body.orientation.axis) || !std::isfinite(body.orientation.angle_deg)) return false;
  if (body.shape == BodyShape::Sphere) return body.radius > 0.0 && std::isfinite(body.radius);
  const Vec3 h = body.half_extents;
  return isFinite(h) && h.x > 0.0 && h.y > 0.0 && h.z > 0.0;
}

/// Which bodies the joints connect: each body's set representative.
std::vector<std::size_t> connectedGroups(const Structure& structure) {
  DisjointSets sets(structure.bodies.size());
  auto join = [&](const std::string& a, const std::string& b) {
    auto ia = structure.findBody(a), ib = structure.findBody(b);
    if (ia && ib) sets.join(*ia, *ib);
  };
  for (const HingeJoint& hinge : structure.hinges) join(hinge.body0, hinge.body1);
  for (const FixedJoint& joint : structure.fixed_joints) join(joint.body0, joint.body1);
  std::vector<std::size_t> group(structure.bodies.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = sets.root(i);
  return group;
}

}  // namespace

PlacedShape placedShape(const Body& body, Vec3 offset) {
  PlacedShape placed;
  placed.shape = body.shape;
  placed.centre = body.position + offset;
  placed.half_extents = body.half_extents;
  placed.radius = body.radius;
  const double length = gac::length(body.orientation.axis);
  if (body.orientation.angle_deg != 0.0 && length > 1e-12) {
    const Vec3 axis = body.orientation.axis * (1.0 / length);
    const double angle = radians(body.orientation.angle_deg);
    for (Vec3& a : placed.axes) a = rotated(a, axis, angle);
  }
  return placed;
}

double halfExtentAlong(const PlacedShape& shape, Vec3 direction) {
  if (shape.shape == BodyShape::Sphere) return shape.radius;
  double r = 0.0;
  for (int i = 0; i < 3; ++i) r += component(shape.half_extents, i) * std::abs(dot(shape.axes[i], direction));
  return r;
}

double lowestPoint(const PlacedShape& shape) { return shape.centre.y - halfExtentAlong(shape, {0.0, 1.0, 0.0}); }

double penetrationDepth(const PlacedShape& a, const PlacedShape& b) {
  if (a.shape == BodyShape::Sphere && b.shape == BodyShape::Sphere)
    return a.radius + b.radius - length(b.centre - a.centre);
  if (a.shape == BodyShape::Sphere) return sphereBoxDepth(a, b);
  if (b.shape == BodyShape::Sphere) return sphereBoxDepth(b, a);
  return boxBoxDepth(a, b);
}

std::vector<StartOverlap> findStartOverlaps(const Project& project) {
  const Structure& structure = project.structure;
  const std::size_t count = structure.bodies.size();
  std::vector<std::optional<PlacedShape>> shapes(count);
  for (std::size_t i = 0; i < count; ++i)
    if (usable(structure.bodies[i])) shapes[i] = placedShape(structure.bodies[i], project.evolution.structure_position);
  const std::vector<std::size_t> group = connectedGroups(structure);
  std::vector<StartOverlap> found;
  for (std::size_t i = 0; i < count; ++i) {
    if (!shapes[i]) continue;
    const Body& body = structure.bodies[i];
    if (project.scene.has_ground && !body.is_static) {
      const double depth = -lowestPoint(*shapes[i]);
      if (depth > kStartOverlapTolerance) found.push_back({i, std::nullopt, depth});
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!shapes[j] || group[i] == group[j] || (body.is_static && structure.bodies[j].is_static)) continue;
      const double depth = penetrationDepth(*shapes[i], *shapes[j]);
      if (depth > kStartOverlapTolerance) found.push_back({i, j, depth});
    }
  }
  return found;
}

}  // namespace gac
