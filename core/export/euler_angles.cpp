#include "core/export/euler_angles.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/vec_math.hpp"

namespace gac::exports {

namespace {

/// `angle` plus the whole number of turns that brings it nearest `reference` (degrees).
double nearestTurn(double angle, double reference) {
  return angle + 360.0 * std::round((reference - angle) / 360.0);
}

}  // namespace

EulerZxy eulerZxyFromQuat(const Quat& unnormalised, const EulerZxy& near) {
  // Normalised first: simulated (float) quaternions are off unit length by up to ~1e-7,
  // which near x = +-90 degrees would push sin x past 1 and clamp away a real angle.
  const double norm = std::sqrt(unnormalised.x * unnormalised.x + unnormalised.y * unnormalised.y +
                                unnormalised.z * unnormalised.z + unnormalised.w * unnormalised.w);
  const Quat q = norm > 0.0 ? Quat{unnormalised.x / norm, unnormalised.y / norm, unnormalised.z / norm,
                                             unnormalised.w / norm}
                                 : Quat{};
  // Rotation matrix entries m[row][column] of the unit quaternion.
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const double m00 = 1 - 2 * (yy + zz), m01 = 2 * (xy - wz);
  const double m10 = 2 * (xy + wz), m11 = 1 - 2 * (xx + zz);
  const double m20 = 2 * (xz - wy), m21 = 2 * (yz + wx), m22 = 1 - 2 * (xx + yy);
  // Rz Rx Ry has m21 = sin x, m01 = -sin z cos x, m11 = cos z cos x, m20 = -cos x sin y, m22 = cos x cos y.
  EulerZxy angles;
  const double sx = std::clamp(m21, -1.0, 1.0);
  // atan2 of sin x and cos x (from the other entries of the row and column) stays exact
  // near +-90 degrees, where asin alone loses half the digits.
  const double cx = std::hypot(m01, m11);
  angles.x = degrees(std::atan2(sx, cx));
  if (cx > 1e-12) {
    angles.z = degrees(std::atan2(-m01, m11));
    angles.y = degrees(std::atan2(-m20, m22));
  } else {
    // Gimbal lock: Rz(z) Rx(+-90) Ry(y) depends on z + y (x = +90) or z - y (x = -90) only;
    // y keeps its previous value and z takes the rest.
    const double combined = degrees(std::atan2(m10, m00));
    angles.y = near.y;
    angles.z = sx > 0 ? combined - near.y : combined + near.y;
  }
  // Rz(z + 180) Rx(180 - x) Ry(y + 180) is the same rotation: take whichever lies nearer.
  const EulerZxy other{angles.z + 180.0, 180.0 - angles.x, angles.y + 180.0};
  auto unwrapped = [&](EulerZxy a) {
    return EulerZxy{nearestTurn(a.z, near.z), nearestTurn(a.x, near.x), nearestTurn(a.y, near.y)};
  };
  auto distance = [&](const EulerZxy& a) {
    return std::abs(a.z - near.z) + std::abs(a.x - near.x) + std::abs(a.y - near.y);
  };
  const EulerZxy first = unwrapped(angles);
  const EulerZxy second = unwrapped(other);
  return distance(second) < distance(first) ? second : first;
}

Quat quatFromEulerZxy(const EulerZxy& angles) {
  return quatFromAxisAngle({0, 0, 1}, radians(angles.z)) *
         quatFromAxisAngle({1, 0, 0}, radians(angles.x)) *
         quatFromAxisAngle({0, 1, 0}, radians(angles.y));
}

}  // namespace gac::exports
