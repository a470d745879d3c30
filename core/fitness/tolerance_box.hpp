#pragma once
// Tolerance boxes: a target with half-sizes per axis inside which the error is zero.

#include "core/model/vec3.hpp"

namespace gac::fitness {

/// Per-axis distance from `position` to the box `centre` +- `half_sizes` on the axes `use`
/// selects (zero inside the box and on unused axes). Half-sizes of 0 make it a point.
Vec3 distanceOutsideBox(const Vec3& position, const Vec3& centre, const Vec3& half_sizes, const AxisFlags& use);

}  // namespace gac::fitness
