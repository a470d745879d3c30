#include "core/model/start_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/validation.hpp"

namespace gac {
namespace {

Body box(const std::string& name, Vec3 position, Vec3 half_extents) {
  Body body;
  body.name = name;
  body.position = position;
  body.half_extents = half_extents;
  return body;
}

Body sphere(const std::string& name, Vec3 position, double radius) {
  Body body;
  body.name = name;
  body.shape = BodyShape::Sphere;
  body.position = position;
  body.radius = radius;
  return body;
}

TEST(StartOverlap, LowestPointFollowsSizeAndRotation) {
  EXPECT_DOUBLE_EQ(lowestPoint(placedShape(box("A", {0, 0.5, 0}, {0.5, 1.3, 0.5}))), -0.8);
  EXPECT_DOUBLE_EQ(lowestPoint(placedShape(sphere("S", {0, 1, 0}, 0.25))), 0.75);
  Body tilted = box("T", {0, 1, 0}, {1, 0.1, 0.1});
  tilted.orientation = {90.0, {0, 0, 1}};  // the long side now stands upright
  EXPECT_NEAR(lowestPoint(placedShape(tilted)), 0.0, 1e-12);
  EXPECT_NEAR(lowestPoint(placedShape(tilted, {0, 0.5, 0})), 0.5, 1e-12);
}

TEST(StartOverlap, PenetrationDepthOfEveryShapePair) {
  // Boxes side by side: 0.2 into each other along x; touching; apart.
  EXPECT_NEAR(penetrationDepth(placedShape(box("A", {0, 0, 0}, {0.5, 0.5, 0.5})), placedShape(box("B", {0.8, 0, 0}, {0.5, 0.5, 0.5}))),
              0.2, 1e-12);
  EXPECT_NEAR(penetrationDepth(placedShape(box("A", {0, 0, 0}, {0.5, 0.5, 0.5})), placedShape(box("B", {1.0, 0, 0}, {0.5, 0.5, 0.5}))),
              0.0, 1e-12);
  EXPECT_LT(penetrationDepth(placedShape(box("A", {0, 0, 0}, {0.5, 0.5, 0.5})), placedShape(box("B", {2, 0, 0}, {0.5, 0.5, 0.5}))), 0.0);
  // A box turned 45 degrees whose corner points at a neighbour that its bounding box reaches.
  Body diamond = box("D", {0, 0, 0}, {0.5, 0.5, 0.5});
  diamond.orientation = {45.0, {0, 0, 1}};
  EXPECT_LT(penetrationDepth(placedShape(diamond), placedShape(box("B", {1.2, 1.2, 0}, {0.5, 0.5, 0.5}))), 0.0);
  EXPECT_NEAR(penetrationDepth(placedShape(diamond), placedShape(box("B", {1.2, 0, 0}, {0.5, 0.5, 0.5}))),
              std::sqrt(0.5) + 0.5 - 1.2, 1e-9);
  // Spheres: with each other, outside a box, and with the centre inside a box.
  EXPECT_NEAR(penetrationDepth(placedShape(sphere("S", {0, 0, 0}, 0.5)), placedShape(sphere("T", {0.9, 0, 0}, 0.5))), 0.1, 1e-12);
  EXPECT_NEAR(penetrationDepth(placedShape(sphere("S", {0, 0.9, 0}, 0.5)), placedShape(box("B", {0, 0, 0}, {0.5, 0.5, 0.5}))), 0.1,
              1e-12);
  EXPECT_NEAR(penetrationDepth(placedShape(box("B", {0, 0, 0}, {0.5, 0.5, 0.5})), placedShape(sphere("S", {0, 0.3, 0}, 0.1))), 0.3,
              1e-12);
}

/// A torso over a leg, joined by a hinge, standing on the ground; and a loose ball.
Project character() {
  Project project;
  project.structure.bodies = {box("Torso", {0, 2.3, 0}, {0.5, 0.3, 0.3}), box("Leg", {-0.3, 1.1, 0}, {0.15, 0.9, 0.15}),
                              sphere("Ball", {2, 0.5, 0}, 0.5)};
  HingeJoint hip;
  hip.name = "Hip";
  hip.body0 = "Torso";
  hip.body1 = "Leg";
  hip.anchor = {-0.3, 2.0, 0};
  project.structure.hinges = {hip};
  project.task.controlled_joints = {"Hip"};
  return project;
}

TEST(StartOverlap, CharacterStandingOnTheGroundHasNone) {
  Project project = character();
  project.structure.bodies[1].position.y = 1.05;  // the leg reaches 0.1 into the torso: joined, so fine
  project.structure.bodies[1].half_extents.y = 1.05;
  EXPECT_TRUE(findStartOverlaps(project).empty());
}

TEST(StartOverlap, BodyInTheGroundAndBodiesNotJoined) {
  Project project = character();
  project.structure.bodies[2].position = {0.2, 0.4, 0};  // the ball: 0.1 in the ground, and into the leg
  auto found = findStartOverlaps(project);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].body, 2u);
  EXPECT_FALSE(found[0].other);
  EXPECT_NEAR(found[0].depth, 0.1, 1e-12);
  EXPECT_EQ(found[1].body, 2u);
  EXPECT_EQ(found[1].other, std::optional<std::size_t>(1));
  EXPECT_NEAR(found[1].depth, 0.15, 1e-12);
  // Without a ground only the bodies count; lifted by the structure position, nothing is in the ground.
  project.scene.has_ground = false;
  EXPECT_EQ(findStartOverlaps(project).size(), 1u);
  project.scene.has_ground = true;
  project.evolution.structure_position = {0, 0.2, 0};
  EXPECT_EQ(findStartOverlaps(project).size(), 1u);
}

TEST(StartOverlap, StaticBodiesMayStandInTheGroundAndInEachOther) {
  Project project = character();
  Body post = box("Post", {5, 0, 0}, {0.2, 1, 0.2});
  post.is_static = true;
  Body sign = box("Sign", {5, 1, 0}, {0.5, 0.2, 0.1});
  sign.is_static = true;
  project.structure.bodies.push_back(post);
  project.structure.bodies.push_back(sign);
  EXPECT_TRUE(findStartOverlaps(project).empty());
  project.structure.bodies[2].position = {5, 0.5, 0.5};  // the ball rolls into the post
  ASSERT_EQ(findStartOverlaps(project).size(), 1u);
}

TEST(StartOverlap, ValidationWarnsAtTheBodysPosition) {
  Project project = character();
  project.structure.bodies[1].half_extents.y = 1.3;  // resized about its centre: 0.4 into the ground
  SourceIndex sources{{"/structure/bodies/1/position", SourceRef{"biped.gac.json", 17, "/structure/bodies/1/position"}}};
  EXPECT_EQ(validateProject(project, sources).toString(),
            "biped.gac.json:17: /structure/bodies/1/position: warning: body \"Leg\" starts 0.2 inside the ground (its "
            "lowest point is at y = -0.2): the physics will throw it out; lift it above y = 0\n");
  project = character();
  project.structure.bodies[2].position = {0.9, 2.3, 0};  // the ball in the torso
  EXPECT_EQ(validateProject(project).toString(),
            "<input>:0: /structure/bodies/2/position: warning: body \"Ball\" starts 0.1 inside body \"Torso\", which no "
            "joint connects it to: the physics will push them apart; move one of them\n");
}

}  // namespace
}  // namespace gac
