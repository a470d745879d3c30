#include "core/fitness/tolerance_box.hpp"

#include <gtest/gtest.h>

#include "core/fitness/desired_path.hpp"

namespace gac::fitness {
namespace {

TEST(ToleranceBox, InsideTheBoxIsZeroOnEveryAxis) {
  const Vec3 d = distanceOutsideBox({1.4, 2.0, -0.9}, {1.0, 2.0, -1.0}, {0.5, 0.0, 0.1}, {});
  EXPECT_EQ(d, (Vec3{0.0, 0.0, 0.0}));
}

TEST(ToleranceBox, OutsideIsTheDistanceToTheBoxFacePerAxis) {
  const Vec3 d = distanceOutsideBox({2.0, 0.0, 3.0}, {0.0, 0.0, 0.0}, {0.5, 1.0, 1.0}, {});
  EXPECT_DOUBLE_EQ(d.x, 1.5);
  EXPECT_DOUBLE_EQ(d.y, 0.0);
  EXPECT_DOUBLE_EQ(d.z, 2.0);
  // Below the box counts the same as above it.
  EXPECT_DOUBLE_EQ(distanceOutsideBox({-2.0, 0, 0}, {0, 0, 0}, {0.5, 0, 0}, {}).x, 1.5);
}

TEST(ToleranceBox, ZeroHalfSizeIsAPointAndUnusedAxesAreIgnored) {
  const Vec3 d = distanceOutsideBox({1.0, 5.0, -2.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {true, false, true});
  EXPECT_DOUBLE_EQ(d.x, 1.0);
  EXPECT_DOUBLE_EQ(d.y, 0.0);
  EXPECT_DOUBLE_EQ(d.z, 2.0);
}

TEST(ToleranceBox, NegativeHalfSizesActLikeTheirMagnitude) {
  EXPECT_DOUBLE_EQ(distanceOutsideBox({2.0, 0, 0}, {0, 0, 0}, {-0.5, 0, 0}, {}).x, 1.5);
}

TEST(DesiredPath, InterpolatesLinearlyAndHoldsOutsideItsWaypoints) {
  DesiredPath path;
  path.addWaypoint(2, {5.0, 10.0});
  path.addWaypoint(2, {0.0, 0.0});
  path.addWaypoint(2, {2.5, 2.0});  // a key-pose bends the path
  path.addWaypoint(0, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(path.at(1.25).z, 1.0);
  EXPECT_DOUBLE_EQ(path.at(2.5).z, 2.0);
  EXPECT_DOUBLE_EQ(path.at(3.75).z, 6.0);
  EXPECT_DOUBLE_EQ(path.at(-1.0).z, 0.0);
  EXPECT_DOUBLE_EQ(path.at(7.0).z, 10.0);
  EXPECT_DOUBLE_EQ(path.at(3.0).x, 1.0);
  EXPECT_DOUBLE_EQ(path.at(3.0).y, 0.0);
}

}  // namespace
}  // namespace gac::fitness
