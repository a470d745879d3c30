#pragma once
// The editor's and renderer's 3-D math on top of core's (core/util/vec_math.hpp): angle-axis
// rotations as the project stores them, rays, and 4x4 matrices (column-major, as OpenGL
// wants them). Doubles throughout; the renderer converts to float when uploading.

#include <array>
#include <cmath>

#include "core/model/vec3.hpp"

namespace gac::editor {

/// The rotation of `angle_deg` degrees about `axis` (any length; zero axis = identity).
Quat quatFromAngleAxis(const AngleAxis& rotation);
/// Back to angle (degrees, in [0, 180]) and a unit axis; the identity gives 0 about +Y.
AngleAxis angleAxisFromQuat(Quat q);

/// A ray from `origin` along unit `direction`.
struct Ray {
  Vec3 origin;
  Vec3 direction;
  Vec3 at(double t) const { return origin + direction * t; }
};

/// A 4x4 matrix, column-major: m[column * 4 + row].
struct Mat4 {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double& at(int row, int column) { return m[column * 4 + row]; }
  double at(int row, int column) const { return m[column * 4 + row]; }
  /// Column-major floats for glUniformMatrix4fv.
  std::array<float, 16> toFloats() const;
};

Mat4 operator*(const Mat4& a, const Mat4& b);
/// `p` transformed as a point (w = 1), divided by the resulting w.
Vec3 transformPoint(const Mat4& matrix, Vec3 p);
/// The 4-component product matrix * (p, 1).
std::array<double, 4> transformHomogeneous(const Mat4& matrix, Vec3 p);
Mat4 translation(Vec3 offset);
Mat4 scaling(Vec3 factors);
Mat4 rotation(const Quat& q);
/// A right-handed view matrix looking from `eye` at `target`.
Mat4 lookAt(Vec3 eye, Vec3 target, Vec3 up);
/// OpenGL perspective projection; `fov_y` in radians.
Mat4 perspective(double fov_y, double aspect, double near_plane, double far_plane);
/// The general inverse; a singular matrix gives the identity.
Mat4 inverse(const Mat4& matrix);

}  // namespace gac::editor
