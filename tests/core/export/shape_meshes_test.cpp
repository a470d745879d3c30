#include "core/export/shape_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gac::exports {
namespace {

/// Every triangle faces away from the shape's centre, has area, and normals are unit length.
void checkClosedOutwardMesh(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const float* n = &mesh.normals[3 * v];
    EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6);
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const float* a = &mesh.positions[3 * std::size_t{mesh.indices[t]}];
    const float* b = &mesh.positions[3 * std::size_t{mesh.indices[t + 1]}];
    const float* c = &mesh.positions[3 * std::size_t{mesh.indices[t + 2]}];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double centre[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    EXPECT_GT(n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2], 0.0) << "triangle " << t / 3;
  }
}

TEST(ShapeMeshes, BoxHasFlatOutwardFaces) {
  const TriangleMesh box = boxMesh({0.5, 1.0, 2.0});
  EXPECT_EQ(box.vertexCount(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  checkClosedOutwardMesh(box);
  for (std::size_t v = 0; v < box.vertexCount(); ++v) {
    EXPECT_FLOAT_EQ(std::abs(box.positions[3 * v]), 0.5f);
    EXPECT_FLOAT_EQ(std::abs(box.positions[3 * v + 2]), 2.0f);
  }
}

TEST(ShapeMeshes, UvSphereLiesOnItsRadius) {
  const TriangleMesh sphere = uvSphereMesh(0.75, 24, 12);
  EXPECT_EQ(sphere.vertexCount(), 25u * 13u);
  EXPECT_EQ(sphere.indices.size(), 3u * 2u * 24u * 11u);  // two triangles per quad, one at each pole band
  checkClosedOutwardMesh(sphere);
  for (std::size_t v = 0; v < sphere.vertexCount(); ++v) {
    const float* p = &sphere.positions[3 * v];
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 0.75, 1e-6);
  }
}

TEST(ShapeMeshes, GroundFacesUp) {
  const TriangleMesh ground = groundMesh(-1, 2, -3, 4);
  ASSERT_EQ(ground.indices.size(), 6u);
  for (std::size_t t = 0; t < 6; t += 3) {
    const float* a = &ground.positions[3 * std::size_t{ground.indices[t]}];
    const float* b = &ground.positions[3 * std::size_t{ground.indices[t + 1]}];
    const float* c = &ground.positions[3 * std::size_t{ground.indices[t + 2]}];
    const double ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
    EXPECT_GT(ny, 0.0);
  }
}

}  // namespace
}  // namespace gac::exports
