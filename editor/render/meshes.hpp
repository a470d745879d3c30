#pragma once
// GPU meshes the renderer draws: a unit cube (half-extent 1), a unit sphere and a
// full-screen triangle. Positions and normals interleaved.

#include <epoxy/gl.h>

namespace gac::editor {

class GpuMesh {
 public:
  GpuMesh() = default;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  ~GpuMesh();
  /// Uploads interleaved (position, normal) vertices and triangle indices.
  void upload(const float* vertices, int vertex_count, const unsigned* indices, int index_count);
  void draw() const;

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  int index_count_ = 0;
};

/// A cube from -1 to 1 with flat face normals.
void buildUnitCube(GpuMesh& mesh);
/// A sphere of radius 1 with smooth normals.
void buildUnitSphere(GpuMesh& mesh, int slices, int stacks);

}  // namespace gac::editor
