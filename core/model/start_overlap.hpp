#pragma once
// Bodies that start where the physics cannot leave them: inside the ground, or inside a
// body that no chain of joints connects them to (the solver pushes such shapes apart at
// the first step and throws the character). Shape geometry in the start pose only.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/model/project.hpp"

namespace gac {

/// Shapes that go less deep than this into each other or into the ground only touch (length units).
inline constexpr double kStartOverlapTolerance = 1e-3;

/// A body's shape where it starts: centre, unit axes (the body's rotated x, y, z) and size.
struct PlacedShape {
  BodyShape shape = BodyShape::Box;
  Vec3 centre;
  std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  Vec3 half_extents;  // boxes
  double radius = 0;  // spheres
};

/// The shape of `body` in its start pose, moved by `offset` (the structure position).
PlacedShape placedShape(const Body& body, Vec3 offset = {});
/// Half the shape's extent along the unit direction `direction` (its bounding slab).
double halfExtentAlong(const PlacedShape& shape, Vec3 direction);
/// The world height of the shape's lowest point.
double lowestPoint(const PlacedShape& shape);
/// How deep the two shapes go into each other: positive when they overlap, zero or negative
/// when they touch or are apart (then not necessarily their distance).
double penetrationDepth(const PlacedShape& a, const PlacedShape& b);

/// One body that starts inside the ground (`other` empty) or inside body `other`.
struct StartOverlap {
  std::size_t body = 0;
  std::optional<std::size_t> other;
  double depth = 0.0;  // length units, > kStartOverlapTolerance
};

/// Every dynamic body whose lowest point starts below the ground (when the scene has one,
/// with the structure position applied), and every pair of bodies, not both static, that
/// start inside each other although no chain of joints connects them. A pair is reported
/// once, on the later body. Bodies with a non-positive or non-finite size are left out
/// (validation reports those).
std::vector<StartOverlap> findStartOverlaps(const Project& project);

}  // namespace gac
