#pragma once
// The one 3-D math layer of core and editor: Vec3 and Quat (Bullet's member order: vector
// part x, y, z, scalar w), their operators, the up axis and tilt of an orientation, and
// degree/radian conversion. Doubles throughout. Our own rather than glm: these few
// inline functions fix the order of every floating-point operation the simulation's bits
// depend on (glm's quaternion products and normalisations round differently), and they
// work on the model's plain Vec3 without conversions. The editor's 4x4 matrices and rays
// build on it in editor/math/view_math.hpp.

#include <cmath>
#include <numbers>

namespace gac {

/// A 3-vector in world or local units (Y up, forward +Z).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// A unit rotation quaternion (x, y, z vector part, w scalar part).
struct Quat {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
  friend bool operator==(const Quat&, const Quat&) = default;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
/// `a` scaled to unit length; the zero vector stays zero.
inline Vec3 normalised(Vec3 a) {
  const double l = length(a);
  return l > 0.0 ? (1.0 / l) * a : Vec3{};
}
/// a + (b - a) * t.
inline Vec3 lerp(Vec3 a, Vec3 b, double t) { return a + (b - a) * t; }
inline bool isFinite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
/// Component `i` (0 = x, 1 = y, 2 = z).
inline double& component(Vec3& v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
inline double component(const Vec3& v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
/// The unit vector along axis `i` (0 = x, 1 = y, 2 = z).
inline Vec3 unitAxis(int i) { return {i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0}; }

/// The rotation `a` after `b`.
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
/// The inverse rotation of a unit quaternion.
inline Quat conjugate(Quat q) { return {-q.x, -q.y, -q.z, q.w}; }

/// The rotation by `angle` radians about the unit `axis`.
inline Quat quatFromAxisAngle(Vec3 axis, double angle) {
  const double s = std::sin(angle / 2.0);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle / 2.0)};
}

/// `v` rotated by the unit quaternion `q`.
inline Vec3 rotate(Quat q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

/// The world direction of the local +Y axis of the unit orientation `q`: q (0, 1, 0) q*,
/// the second column of its rotation matrix.
inline Vec3 upAxis(const Quat& q) {
  return {2.0 * (q.x * q.y - q.w * q.z), 1.0 - 2.0 * (q.x * q.x + q.z * q.z), 2.0 * (q.y * q.z + q.w * q.x)};
}

constexpr double kPi = std::numbers::pi;
inline double radians(double degrees) { return degrees * (kPi / 180.0); }
inline double degrees(double radians) { return radians * (180.0 / kPi); }

}  // namespace gac
