#include "editor/viewport/gizmo_math.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

TEST(GizmoMath, AxisDragFollowsTheRayAlongTheAxis) {
  // Looking down -z at a handle along x through the origin: a ray through x = 2.5 drags to 2.5.
  Ray ray{{2.5, 0.3, 10}, {0, 0, -1}};
  auto t = axisParameterUnderRay(ray, {0, 0, 0}, {1, 0, 0}, {0, 0, -1});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.5, 1e-9);
  // An oblique view still projects onto the axis.
  Vec3 forward = normalised(Vec3{0, -1, -1});
  Ray oblique{Vec3{-1.0, 5, 5}, forward};
  auto s = axisParameterUnderRay(oblique, {0, 0, 0}, {1, 0, 0}, forward);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, -1.0, 1e-9);
}

TEST(GizmoMath, LookingDownTheAxisGivesNothing) {
  EXPECT_FALSE(axisParameterUnderRay(Ray{{0, 0, 10}, {0, 0, -1}}, {0, 0, 0}, {0, 0, 1}, {0, 0, -1}));
}

TEST(GizmoMath, RotationAngleIsSignedAboutTheAxis) {
  Vec3 axis{0, 1, 0};
  auto start = directionInRotationPlane(Ray{{1, 5, 0}, {0, -1, 0}}, {0, 0, 0}, axis);
  auto end = directionInRotationPlane(Ray{{0, 5, -1}, {0, -1, 0}}, {0, 0, 0}, axis);
  ASSERT_TRUE(start && end);
  // From +x to -z is +90 degrees about +y (right-handed).
  EXPECT_NEAR(signedAngle(*start, *end, axis), kPi / 2, 1e-9);
  EXPECT_NEAR(signedAngle(*end, *start, axis), -kPi / 2, 1e-9);
}

TEST(GizmoMath, ViewPlanePointAndScreenDistance) {
  auto p = pointOnViewPlane(Ray{{1, 2, 10}, {0, 0, -1}}, {0, 0, 3}, {0, 0, -1});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->z, 3.0, 1e-12);
  EXPECT_NEAR(p->x, 1.0, 1e-12);
  EXPECT_NEAR(distanceToSegment(5, 5, 0, 0, 10, 0), 5.0, 1e-12);
  EXPECT_NEAR(distanceToSegment(-3, 4, 0, 0, 10, 0), 5.0, 1e-12);
  EXPECT_NEAR(snap(0.26, 0.1), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(snap(0.26, 0.0), 0.26);
}

}  // namespace
}  // namespace gac::editor
