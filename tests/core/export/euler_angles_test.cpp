#include "core/export/euler_angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/util/vec_math.hpp"

namespace gac::exports {
namespace {

double turnBetween(const Quat& a, const Quat& b) {
  const Quat d = conjugate(a) * b;
  return 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
}

TEST(EulerAngles, RandomRotationsRoundTrip) {
  std::mt19937 engine(5);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 2000; ++i) {
    Quat q{normal(engine), normal(engine), normal(engine), normal(engine)};
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    q = {q.x / n, q.y / n, q.z / n, q.w / n};
    const EulerZxy angles = eulerZxyFromQuat(q);
    EXPECT_LT(turnBetween(q, quatFromEulerZxy(angles)), 1e-9) << i;
  }
}

TEST(EulerAngles, AnyPreviousAnglesGiveTheSameRotation) {
  std::mt19937 engine(8);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> degrees(-400.0, 400.0);
  for (int i = 0; i < 5000; ++i) {
    Quat q{normal(engine), normal(engine), normal(engine), normal(engine)};
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    q = {q.x / n, q.y / n, q.z / n, q.w / n};
    const EulerZxy near{degrees(engine), degrees(engine), degrees(engine)};
    EXPECT_LT(turnBetween(q, quatFromEulerZxy(eulerZxyFromQuat(q, near))), 1e-9) << i;
  }
}

TEST(EulerAngles, QuaternionsOffUnitLengthNearNinetyDegrees) {
  // A float quaternion 3e-7 off unit length, turned just past x = -90 degrees (a hip swung
  // forward): its angles are still the rotation's, not clamped to -90.
  for (double x : {-90.03, -89.97, 90.02}) {
    Quat q = quatFromAxisAngle({1, 0, 0}, radians(x));
    const double scale = 1.0 + 3e-7;
    const Quat off{q.x * scale, q.y * scale, q.z * scale, q.w * scale};
    EXPECT_LT(turnBetween(q, quatFromEulerZxy(eulerZxyFromQuat(off, {0.0, x, 0.0}))), 1e-9) << x;
  }
}

TEST(EulerAngles, SingleAxesComeOutOnTheirChannel) {
  const EulerZxy z = eulerZxyFromQuat(quatFromAxisAngle({0, 0, 1}, radians(30)));
  EXPECT_NEAR(z.z, 30.0, 1e-9);
  EXPECT_NEAR(z.x, 0.0, 1e-9);
  EXPECT_NEAR(z.y, 0.0, 1e-9);
  const EulerZxy x = eulerZxyFromQuat(quatFromAxisAngle({1, 0, 0}, radians(-50)));
  EXPECT_NEAR(x.x, -50.0, 1e-9);
  const EulerZxy y = eulerZxyFromQuat(quatFromAxisAngle({0, 1, 0}, radians(100)));
  EXPECT_NEAR(y.y, 100.0, 1e-9);
}

TEST(EulerAngles, CurvesStayContinuousThroughWholeTurnsAndGimbalLock) {
  // A body spinning about y for two turns, and one pitching over the top about x.
  EulerZxy previous;
  for (int step = 0; step <= 720; ++step) {
    const EulerZxy angles = eulerZxyFromQuat(quatFromAxisAngle({0, 1, 0}, radians(step)), previous);
    EXPECT_NEAR(angles.y, step, 1e-6);
    previous = angles;
  }
  previous = {};
  for (int step = 0; step <= 360; ++step) {
    const Quat q = quatFromAxisAngle({1, 0, 0}, radians(step));
    const EulerZxy angles = eulerZxyFromQuat(q, previous);
    EXPECT_LT(turnBetween(q, quatFromEulerZxy(angles)), 1e-6) << step;
    EXPECT_LT(std::abs(angles.z - previous.z) + std::abs(angles.x - previous.x) + std::abs(angles.y - previous.y), 2.5)
        << "jump at " << step;
    previous = angles;
  }
}

}  // namespace
}  // namespace gac::exports
