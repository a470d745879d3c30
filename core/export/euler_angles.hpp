#pragma once
// Rotations as the Euler angles BVH files use: "Zrotation Xrotation Yrotation", the
// rotation R = Rz(z) Rx(x) Ry(y) acting on column vectors, angles in degrees.

#include "core/sim/model.hpp"

namespace gac::exports {

struct EulerZxy {
  double z = 0.0;  // degrees
  double x = 0.0;
  double y = 0.0;
};

/// The angles of unit quaternion `q`: of the two solutions (x in [-90, 90] or beyond), moved
/// by whole turns, the one nearest `near` (the previous frame's), so that curves do not jump.
EulerZxy eulerZxyFromQuat(const Quat& q, const EulerZxy& near = {});

/// The quaternion of the rotation Rz(z) Rx(x) Ry(y).
Quat quatFromEulerZxy(const EulerZxy& angles);

}  // namespace gac::exports
