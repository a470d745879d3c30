#pragma once
// Triangle meshes of the bodies' shapes for file exports: a box with flat face normals, a
// UV sphere with smooth normals and the ground as a quad, in the shape's own frame.

#include <cstdint>
#include <vector>

#include "core/model/vec3.hpp"

namespace gac::exports {

struct TriangleMesh {
  std::vector<float> positions;       // x, y, z per vertex
  std::vector<float> normals;         // unit x, y, z per vertex
  std::vector<std::uint16_t> indices;  // three per triangle, counter-clockwise seen from outside
  std::size_t vertexCount() const { return positions.size() / 3; }
};

/// A box from -half_extents to +half_extents: 24 vertices (4 per face), 12 triangles.
TriangleMesh boxMesh(Vec3 half_extents);
/// A sphere of `radius` about the origin: `stacks` bands from pole to pole, `slices` around +Y.
TriangleMesh uvSphereMesh(double radius, int slices = 32, int stacks = 16);
/// The square [min_x, max_x] x [min_z, max_z] at y = 0, facing +Y.
TriangleMesh groundMesh(double min_x, double max_x, double min_z, double max_z);

}  // namespace gac::exports
