// The structure carried to the shown pose: bodies where the animation puts them, hinge
// anchors and axes moving rigidly with their first body, the COM following.

#include "editor/viewport/shown_pose.hpp"

#include <gtest/gtest.h>

#include "editor/edit/structure_edits.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {
namespace {

Structure twoBodiesAndAHinge() {
  Structure structure;
  Body rear;
  rear.name = "rear";
  rear.position = {0, 1, -1};
  rear.mass = 1.0;
  Body front = rear;
  front.name = "front";
  front.position = {0, 1, 1};
  front.mass = 0.5;
  structure.bodies = {rear, front};
  HingeJoint hinge;
  hinge.name = "middle";
  hinge.body0 = "rear";
  hinge.body1 = "front";
  hinge.anchor = {0, 1.5, 0};
  hinge.axis = {1, 0, 0};
  structure.hinges = {hinge};
  return structure;
}

void expectNear(Vec3 actual, Vec3 expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-9);
  EXPECT_NEAR(actual.y, expected.y, 1e-9);
  EXPECT_NEAR(actual.z, expected.z, 1e-9);
}

TEST(ShownPose, CarriesHingesWithTheirFirstBody) {
  const Structure structure = twoBodiesAndAHinge();
  // The rear body moved 3 up and 2 forward and turned a quarter about +Y.
  const Quat quarter = quatFromAngleAxis({90.0, {0, 1, 0}});
  std::vector<BodyPlacement> placements = {{{0, 4, 1}, quarter}, {{5, 0.5, 3}, Quat{}}};
  const Structure posed = posedStructure(structure, placements);
  expectNear(posed.bodies[0].position, {0, 4, 1});
  expectNear(posed.bodies[1].position, {5, 0.5, 3});
  // The anchor was 0.5 up and 1 forward (+Z) of the rear body; +Z turned a quarter about +Y is +X.
  expectNear(posed.hinges[0].anchor, {1, 4.5, 1});
  expectNear(posed.hinges[0].axis, {0, 0, -1});
  // The COM follows the shown bodies.
  expectNear(centreOfMass(posed), (Vec3{0, 4, 1} * 1.0 + Vec3{5, 0.5, 3} * 0.5) / 1.5);
}

TEST(ShownPose, WithoutAPlacementPerBodyTheDocumentPoseStays) {
  const Structure structure = twoBodiesAndAHinge();
  EXPECT_TRUE(posedStructure(structure, {}) == structure);
  EXPECT_TRUE(posedStructure(structure, {{{1, 2, 3}, Quat{}}}) == structure);
}

}  // namespace
}  // namespace gac::editor
