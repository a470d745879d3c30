#pragma once
// Small value types shared by the project model.

namespace gac {

/// A 3-vector in world or local units (Y up, forward +Z).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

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

/// An RGB colour, components in [0,1].
struct Colour {
  float r = 0.7f;
  float g = 0.7f;
  float b = 0.7f;
  friend bool operator==(const Colour&, const Colour&) = default;
};

}  // namespace gac
