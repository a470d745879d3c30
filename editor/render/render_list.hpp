#pragma once
// What the 3-D view draws this frame, independent of OpenGL: shapes with a transform,
// colour and flags, and the ground's shadow casters. Built from the editor state by
// the viewport, drawn by SceneRenderer.

#include <vector>

#include "editor/math/view_math.hpp"

namespace gac::editor {

enum class MeshKind { Box, Sphere };

struct RgbaColour {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
  friend bool operator==(const RgbaColour&, const RgbaColour&) = default;
};

struct MeshInstance {
  MeshKind mesh = MeshKind::Box;
  Vec3 position;
  Quat orientation;
  Vec3 half_size{0.5, 0.5, 0.5};  // box half-extents, or the sphere radius in every component
  RgbaColour colour;              // alpha < 1 draws translucent, after the opaque shapes
  bool outlined = false;          // the selection outline
  bool lit = true;                // false: flat colour (markers)
  friend bool operator==(const MeshInstance&, const MeshInstance&) = default;
};

/// A soft contact shadow on the ground under a shape.
struct ShadowCaster {
  Vec3 position;
  double radius = 0.5;  // horizontal extent
  friend bool operator==(const ShadowCaster&, const ShadowCaster&) = default;
};

struct RenderList {
  std::vector<MeshInstance> instances;
  std::vector<ShadowCaster> shadows;
  bool show_ground = true;
  bool show_grid = true;
  RgbaColour outline_colour{1.0f, 0.62f, 0.1f, 1.0f};
  friend bool operator==(const RenderList&, const RenderList&) = default;
};

}  // namespace gac::editor
