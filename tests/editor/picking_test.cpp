#include "editor/viewport/picking.hpp"

#include <gtest/gtest.h>

#include "editor/viewport/camera.hpp"

namespace gac::editor {
namespace {

TEST(Picking, RayHitsBoxFaceAtTheRightDistance) {
  Ray ray{{0, 0, 10}, {0, 0, -1}};
  auto t = intersectBox(ray, {0, 0, 0}, Quat{}, {1, 1, 1});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 9.0, 1e-9);
  EXPECT_FALSE(intersectBox(Ray{{3, 0, 10}, {0, 0, -1}}, {0, 0, 0}, Quat{}, {1, 1, 1}));
}

TEST(Picking, RotatedBoxIsHitWhereItReachesAfterRotation) {
  // A long thin box along x, turned 90 degrees about y, lies along z.
  Quat turned = quatFromAngleAxis({90.0, {0, 1, 0}});
  Ray down{{0, 10, 1.5}, {0, -1, 0}};
  EXPECT_TRUE(intersectBox(down, {0, 0, 0}, turned, {2, 0.5, 0.1}));
  EXPECT_FALSE(intersectBox(down, {0, 0, 0}, Quat{}, {2, 0.5, 0.1}));
}

TEST(Picking, SphereHitFromOutsideAndInside) {
  auto outside = intersectSphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0);
  ASSERT_TRUE(outside);
  EXPECT_NEAR(*outside, 4.0, 1e-9);
  auto inside = intersectSphere(Ray{{0, 0, 0}, {0, 0, -1}}, {0, 0, 0}, 1.0);
  ASSERT_TRUE(inside);
  EXPECT_NEAR(*inside, 1.0, 1e-9);
  EXPECT_FALSE(intersectSphere(Ray{{0, 0, 5}, {0, 0, 1}}, {0, 0, 0}, 1.0));
}

TEST(Picking, NearestBodyWins) {
  Structure structure;
  Body far_box;
  far_box.name = "far";
  far_box.position = {0, 0, -5};
  Body near_sphere;
  near_sphere.name = "near";
  near_sphere.shape = BodyShape::Sphere;
  near_sphere.position = {0, 0, 0};
  structure.bodies = {far_box, near_sphere};
  auto hit = pickBody(Ray{{0, 0, 10}, {0, 0, -1}}, structure);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, 1u);
  EXPECT_NEAR(hit->distance, 9.5, 1e-9);
}

TEST(Camera, RayThroughProjectedPointPassesThroughIt) {
  OrbitCamera camera;
  camera.target = {1, 2, 3};
  camera.distance = 12;
  camera.yaw_deg = 30;
  camera.pitch_deg = 25;
  PixelRect rect{100, 50, 800, 600};
  Vec3 point{2.0, 1.0, -1.0};
  double px = 0, py = 0;
  ASSERT_TRUE(camera.project(rect, point, px, py));
  Ray ray = camera.rayThroughPixel(rect, px, py);
  Vec3 to_point = point - ray.origin;
  double along = dot(to_point, ray.direction);
  EXPECT_NEAR(length(to_point - ray.direction * along), 0.0, 1e-6);
  // The view centre looks at the target.
  ASSERT_TRUE(camera.project(rect, camera.target, px, py));
  EXPECT_NEAR(px, 500.0, 1e-6);
  EXPECT_NEAR(py, 350.0, 1e-6);
}

TEST(Camera, PointsBehindTheEyeDoNotProject) {
  OrbitCamera camera;
  PixelRect rect{0, 0, 100, 100};
  double px = 0, py = 0;
  EXPECT_FALSE(camera.project(rect, camera.eye() - camera.forward() * 5.0, px, py));
}

TEST(Math, InverseUndoesTheViewProjection) {
  OrbitCamera camera;
  Mat4 m = camera.projection(1.5) * camera.view();
  Mat4 identity = m * inverse(m);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(identity.at(r, c), r == c ? 1.0 : 0.0, 1e-9);
}

TEST(Math, AngleAxisRoundTripsThroughQuaternions) {
  AngleAxis rotation{70.0, {0, 0, 2}};
  AngleAxis back = angleAxisFromQuat(quatFromAngleAxis(rotation));
  EXPECT_NEAR(back.angle_deg, 70.0, 1e-9);
  EXPECT_NEAR(back.axis.z, 1.0, 1e-9);
  Vec3 turned = rotate(quatFromAngleAxis({90.0, {0, 0, 1}}), {1, 0, 0});
  EXPECT_NEAR(turned.y, 1.0, 1e-12);
}

}  // namespace
}  // namespace gac::editor
