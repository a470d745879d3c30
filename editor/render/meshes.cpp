#include "editor/render/meshes.hpp"

#include <cmath>
#include <vector>

namespace gac::editor {

GpuMesh::~GpuMesh() {
  if (ebo_) glDeleteBuffers(1, &ebo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const float* vertices, int vertex_count, const unsigned* indices, int index_count) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sizeof(float) * 6 * static_cast<std::size_t>(vertex_count)),
               vertices, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_count * sizeof(unsigned)), indices,
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  index_count_ = index_count;
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void buildUnitCube(GpuMesh& mesh) {
  std::vector<float> vertices;
  std::vector<unsigned> indices;
  // One face per (axis, sign): four corners sharing the face normal.
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      unsigned base = static_cast<unsigned>(vertices.size() / 6);
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (auto& corner : corners) {
        float position[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
        position[axis] = static_cast<float>(sign);
        position[u] = corner[0] * static_cast<float>(sign);
        position[v] = corner[1];
        normal[axis] = static_cast<float>(sign);
        vertices.insert(vertices.end(), {position[0], position[1], position[2], normal[0], normal[1], normal[2]});
      }
      indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  mesh.upload(vertices.data(), static_cast<int>(vertices.size() / 6), indices.data(), static_cast<int>(indices.size()));
}

void buildUnitSphere(GpuMesh& mesh, int slices, int stacks) {
  std::vector<float> vertices;
  std::vector<unsigned> indices;
  const float pi = 3.14159265f;
  for (int stack = 0; stack <= stacks; ++stack) {
    float phi = pi * static_cast<float>(stack) / static_cast<float>(stacks);
    for (int slice = 0; slice <= slices; ++slice) {
      float theta = 2.0f * pi * static_cast<float>(slice) / static_cast<float>(slices);
      float x = std::sin(phi) * std::cos(theta), y = std::cos(phi), z = std::sin(phi) * std::sin(theta);
      vertices.insert(vertices.end(), {x, y, z, x, y, z});
    }
  }
  for (int stack = 0; stack < stacks; ++stack)
    for (int slice = 0; slice < slices; ++slice) {
      unsigned a = static_cast<unsigned>(stack * (slices + 1) + slice);
      unsigned b = a + static_cast<unsigned>(slices + 1);
      indices.insert(indices.end(), {a, a + 1, b, b, a + 1, b + 1});
    }
  mesh.upload(vertices.data(), static_cast<int>(vertices.size() / 6), indices.data(), static_cast<int>(indices.size()));
}

}  // namespace gac::editor
