#include "core/export/shape_meshes.hpp"

#include <cmath>

#include "core/util/vec_math.hpp"

namespace gac::exports {

namespace {

void addVertex(TriangleMesh& mesh, double x, double y, double z, double nx, double ny, double nz) {
  mesh.positions.insert(mesh.positions.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
  mesh.normals.insert(mesh.normals.end(), {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
}

void addQuad(TriangleMesh& mesh, std::uint16_t first) {
  mesh.indices.insert(mesh.indices.end(), {first, static_cast<std::uint16_t>(first + 1), static_cast<std::uint16_t>(first + 2),
                                           first, static_cast<std::uint16_t>(first + 2), static_cast<std::uint16_t>(first + 3)});
}

}  // namespace

TriangleMesh boxMesh(Vec3 e) {
  TriangleMesh mesh;
  // Each face: its normal axis and sign; the corners run counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      double n[3] = {0.0, 0.0, 0.0};
      n[axis] = sign;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const double half[3] = {e.x, e.y, e.z};
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      const auto first = static_cast<std::uint16_t>(mesh.vertexCount());
      for (int c = 0; c < 4; ++c) {
        // On the negative face u and v swap their order so the winding stays outward.
        const double cu = sign > 0 ? corners[c][0] : corners[c][1];
        const double cv = sign > 0 ? corners[c][1] : corners[c][0];
        double p[3];
        p[axis] = sign * half[axis];
        p[u] = cu * half[u];
        p[v] = cv * half[v];
        addVertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2]);
      }
      addQuad(mesh, first);
    }
  return mesh;
}

TriangleMesh uvSphereMesh(double radius, int slices, int stacks) {
  TriangleMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double polar = kPi * i / stacks;  // 0 at +Y
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = 2.0 * kPi * j / slices;
      const double nx = std::sin(polar) * std::sin(azimuth);
      const double ny = std::cos(polar);
      const double nz = std::sin(polar) * std::cos(azimuth);
      addVertex(mesh, radius * nx, radius * ny, radius * nz, nx, ny, nz);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint16_t>(i * row + j);
      const auto b = static_cast<std::uint16_t>(a + row);
      const auto c = static_cast<std::uint16_t>(b + 1);
      const auto d = static_cast<std::uint16_t>(a + 1);
      // The bands at the poles collapse to a point: one triangle each, no degenerate one.
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  return mesh;
}

TriangleMesh groundMesh(double min_x, double max_x, double min_z, double max_z) {
  TriangleMesh mesh;
  addVertex(mesh, min_x, 0.0, min_z, 0.0, 1.0, 0.0);
  addVertex(mesh, min_x, 0.0, max_z, 0.0, 1.0, 0.0);
  addVertex(mesh, max_x, 0.0, max_z, 0.0, 1.0, 0.0);
  addVertex(mesh, max_x, 0.0, min_z, 0.0, 1.0, 0.0);
  addQuad(mesh, 0);
  return mesh;
}

}  // namespace gac::exports
