#pragma once
// Small value types shared by the project model (Vec3 and its math: core/util/vec_math.hpp).

#include "core/util/vec_math.hpp"

namespace gac {

/// A rotation as an angle (degrees) about an axis (need not be unit length).
struct AngleAxis {
  double angle_deg = 0.0;
  Vec3 axis{0.0, 1.0, 0.0};
  friend bool operator==(const AngleAxis&, const AngleAxis&) = default;
};

/// Per-axis switches (use_x/use_y/use_z and the like).
struct AxisFlags {
  bool x = true;
  bool y = true;
  bool z = true;
  friend bool operator==(const AxisFlags&, const AxisFlags&) = default;
};

/// The components of v on the axes `use` selects; the others are zero.
inline Vec3 maskAxes(const Vec3& v, const AxisFlags& use) {
  return {use.x ? v.x : 0.0, use.y ? v.y : 0.0, use.z ? v.z : 0.0};
}
/// Switch `axis` (0 = x, 1 = y, 2 = z).
inline bool component(const AxisFlags& f, int axis) { return axis == 0 ? f.x : axis == 1 ? f.y : f.z; }

/// An RGB colour, components in [0,1].
struct Colour {
  float r = 0.7f;
  float g = 0.7f;
  float b = 0.7f;
  friend bool operator==(const Colour&, const Colour&) = default;
};

}  // namespace gac
