#pragma once
// Small 3-D math for the editor: vector operators on gac::Vec3, quaternions, 4x4
// matrices (column-major, as OpenGL wants them) and rays. Doubles throughout; the
// renderer converts to float when uploading.

#include <array>
#include <cmath>

#include "core/model/vec3.hpp"

namespace gac::editor {

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return a * s; }
inline Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
/// `a` scaled to unit length; the zero vector stays zero.
inline Vec3 normalize(Vec3 a) {
  double l = length(a);
  return l > 0.0 ? a / l : Vec3{};
}
/// Component `i` (0 = x, 1 = y, 2 = z).
inline double& component(Vec3& v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
inline double component(const Vec3& v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
/// The unit vector along axis `i` (0 = x, 1 = y, 2 = z).
inline Vec3 unitAxis(int i) { return {i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0}; }

constexpr double kPi = 3.14159265358979323846;
inline double radians(double degrees) { return degrees * kPi / 180.0; }
inline double degrees(double radians) { return radians * 180.0 / kPi; }

/// A unit quaternion w + xi + yj + zk.
struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

/// The rotation of `angle_deg` degrees about `axis` (any length; zero axis = identity).
Quat quatFromAngleAxis(const AngleAxis& rotation);
/// Back to angle (degrees, in [0, 180]) and a unit axis; the identity gives 0 about +Y.
AngleAxis angleAxisFromQuat(Quat q);
/// The rotation `a` after `b`.
Quat operator*(const Quat& a, const Quat& b);
/// `v` rotated by `q`.
Vec3 rotate(const Quat& q, Vec3 v);
/// The inverse rotation.
Quat conjugate(const Quat& q);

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
