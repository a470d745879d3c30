#pragma once
// Arithmetic on Vec3 for the valuation (the model's Vec3 is a plain value type).

#include <cmath>

#include "core/model/vec3.hpp"

namespace gac::fitness {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 subtract(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 scale(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
/// a + (b - a) * t.
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return add(a, scale(subtract(b, a), t)); }
/// The components of v on the axes `use` selects; the others are zero.
inline Vec3 maskAxes(const Vec3& v, const AxisFlags& use) {
  return {use.x ? v.x : 0.0, use.y ? v.y : 0.0, use.z ? v.z : 0.0};
}
inline double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
inline bool isFinite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
/// Component `axis` (0 = x, 1 = y, 2 = z).
inline double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
inline bool component(const AxisFlags& f, int axis) { return axis == 0 ? f.x : axis == 1 ? f.y : f.z; }

}  // namespace gac::fitness
