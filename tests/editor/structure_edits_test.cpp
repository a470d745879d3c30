#include "editor/edit/structure_edits.hpp"

#include "editor/math/view_math.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

Body box(const std::string& name, Vec3 position) {
  Body body;
  body.name = name;
  body.position = position;
  return body;
}

TEST(StructureEdits, AddedBodiesGetFreshNamesAndStandBesideTheirNeighbour) {
  Project project;
  std::size_t first = addBody(project, BodyShape::Box, std::nullopt);
  std::size_t second = addBody(project, BodyShape::Sphere, first);
  const auto& bodies = project.structure.bodies;
  EXPECT_EQ(bodies[first].name, "Box1");
  EXPECT_EQ(bodies[second].name, "Sphere1");
  EXPECT_DOUBLE_EQ(bodies[first].position.y, 0.5);  // resting on the ground
  EXPECT_DOUBLE_EQ(bodies[second].position.x, bodies[first].position.x + 0.5 + kNewBodyGap + 0.5);
  EXPECT_EQ(addBody(project, BodyShape::Box, std::nullopt), 2u);
  EXPECT_EQ(bodies[2].name, "Box2");
}

TEST(StructureEdits, AddedBodiesLandOnTheGroundClearOfEveryBody) {
  Project project;
  // A torso up in the air, a small foot on the ground and a tall post right of the torso.
  Body torso = box("Torso", {0, 2.3, 0});
  torso.half_extents = {0.5, 0.3, 0.3};
  Body foot = box("Foot", {0, 0.1, 0});
  foot.half_extents = {0.2, 0.1, 0.3};
  Body post = box("Post", {0.9, 1.0, 0});
  post.half_extents = {0.15, 1.0, 0.15};
  project.structure.bodies = {torso, foot, post};
  for (std::size_t neighbour : {0, 1}) {
    std::size_t added = addBody(project, BodyShape::Box, neighbour);
    const Body& body = project.structure.bodies[added];
    EXPECT_DOUBLE_EQ(body.position.y, 0.5) << "beside " << neighbour << ": on the ground, not at the neighbour's height";
    // Right of the torso's side would be inside the post: it goes on past the post.
    EXPECT_DOUBLE_EQ(body.position.x, 0.9 + 0.15 + kNewBodyGap + 0.5 + (neighbour == 0 ? 0.0 : 1.0 + kNewBodyGap))
        << "beside " << neighbour;
  }
  // A rotated neighbour counts with its bounding box.
  Project tilted;
  Body plank = box("Plank", {0, 1.0, 0});
  plank.half_extents = {1.0, 0.1, 0.1};
  plank.orientation = {90.0, {0, 0, 1}};
  tilted.structure.bodies = {plank};
  std::size_t added = addBody(tilted, BodyShape::Sphere, 0);
  EXPECT_NEAR(tilted.structure.bodies[added].position.x, 0.1 + kNewBodyGap + 0.5, 1e-12);
}

TEST(StructureEdits, ResizingABodyOnTheGroundKeepsItsBottomThere) {
  Body before = box("Box1", {0, 0.5, 0});
  Body resized = before;
  resized.half_extents.y = 1.3;
  keepBottomOnGround(resized, before);
  EXPECT_DOUBLE_EQ(resized.position.y, 1.3);
  EXPECT_DOUBLE_EQ(bottomOf(resized), 0.0);
  // A sphere shrinks down onto the ground; a tilted box keeps its lowest corner there.
  Body ball = box("Ball", {0, 0.5, 0});
  ball.shape = BodyShape::Sphere;
  Body smaller = ball;
  smaller.radius = 0.2;
  keepBottomOnGround(smaller, ball);
  EXPECT_DOUBLE_EQ(smaller.position.y, 0.2);
  Body tilted = box("Tilted", {0, 0, 0});
  tilted.orientation = {45.0, {0, 0, 1}};
  tilted.position.y = -bottomOf(tilted);
  Body wider = tilted;
  wider.half_extents.x = 1.0;
  keepBottomOnGround(wider, tilted);
  EXPECT_NEAR(bottomOf(wider), 0.0, 1e-12);
  // A body in the air (a torso) is resized about its centre.
  Body torso = box("Torso", {0, 2.3, 0});
  Body taller = torso;
  taller.half_extents.y = 0.8;
  keepBottomOnGround(taller, torso);
  EXPECT_DOUBLE_EQ(taller.position.y, 2.3);
}

TEST(StructureEdits, HingeJoinsTwoBodiesOnceAndIsControlled) {
  Project project;
  project.structure.bodies = {box("A", {0, 1, 0}), box("B", {2, 1, 0})};
  std::string error;
  auto hinge = addHinge(project, 0, 1, error);
  ASSERT_TRUE(hinge) << error;
  const HingeJoint& h = project.structure.hinges[*hinge];
  EXPECT_EQ(h.body0, "A");
  EXPECT_EQ(h.body1, "B");
  EXPECT_EQ(h.anchor, (Vec3{1.0, 1.0, 0.0}));  // midway across the gap between them
  EXPECT_EQ(h.axis, (Vec3{1.0, 0.0, 0.0}));    // pitch: the character's left-right axis
  EXPECT_EQ(project.task.controlled_joints, std::vector<std::string>{h.name});
  EXPECT_FALSE(addHinge(project, 1, 0, error));
  EXPECT_NE(error.find("already joined"), std::string::npos);
  EXPECT_FALSE(addFixedJoint(project, 0, 0, error));
}

TEST(StructureEdits, HingeAnchorIsWhereTheBodiesMeet) {
  // The torso over a leg: the anchor is the centre of the face they share.
  Project project;
  Body torso = box("Torso", {0, 2.3, 0});
  torso.half_extents = {0.5, 0.3, 0.3};
  Body leg = box("Leg", {-0.3, 1.1, 0});
  leg.half_extents = {0.15, 0.9, 0.15};
  project.structure.bodies = {torso, leg};
  std::string error;
  auto hinge = addHinge(project, 0, 1, error);
  ASSERT_TRUE(hinge) << error;
  EXPECT_NEAR(length(project.structure.hinges[*hinge].anchor - Vec3{-0.3, 2.0, 0.0}), 0.0, 1e-12);
  EXPECT_EQ(project.structure.hinges[*hinge].axis, (Vec3{1, 0, 0}));
  // Another axis on request.
  project.structure.bodies.push_back(box("Foot", {-0.3, -0.3, 0.4}));
  auto ankle = addHinge(project, 1, 2, error, HingeAxis::Roll);
  ASSERT_TRUE(ankle) << error;
  EXPECT_EQ(project.structure.hinges[*ankle].axis, (Vec3{0, 0, 1}));

  // A leg reaching into the torso: the middle of the overlap.
  leg.position.y = 1.2;
  EXPECT_NEAR(length(meetingPoint(torso, leg) - Vec3{-0.3, 2.05, 0.0}), 0.0, 1e-12);
  // A box turned 90 degrees about y still has parallel faces.
  Body turned = leg;
  turned.orientation = {90.0, {0, 1, 0}};
  EXPECT_NEAR(length(meetingPoint(torso, turned) - Vec3{-0.3, 2.05, 0.0}), 0.0, 1e-9);
  // A head (sphere) resting on the torso: the point where it touches.
  Body head = box("Head", {0.1, 2.85, 0});
  head.shape = BodyShape::Sphere;
  head.radius = 0.25;
  EXPECT_NEAR(length(meetingPoint(torso, head) - Vec3{0.1, 2.6, 0.0}), 0.0, 1e-9);
  // An arm tilted 30 degrees, apart from the torso's side: midway between the nearest points.
  Body arm = box("Arm", {1.2, 2.3, 0});
  arm.half_extents = {0.1, 0.4, 0.1};
  arm.orientation = {30.0, {0, 0, 1}};
  Vec3 middle = meetingPoint(torso, arm);
  EXPECT_GT(middle.x, 0.5);  // in the gap, right of the torso's side
  EXPECT_LT(middle.x, 1.2 - 0.1);
  EXPECT_NEAR(middle.z, 0.0, 1e-9);
}

TEST(StructureEdits, RenameFollowsIntoJointsAndGoals) {
  Project project;
  project.structure.bodies = {box("A", {}), box("B", {1, 0, 0})};
  std::string error;
  addHinge(project, 0, 1, error);
  PositionGoal goal;
  goal.body = "B";
  project.task.body_position_goals.push_back(goal);
  project.task.energy_weights["B"] = 2.0;
  EXPECT_TRUE(renameBody(project, 1, "Foot"));
  EXPECT_EQ(project.structure.hinges[0].body1, "Foot");
  EXPECT_EQ(project.task.body_position_goals[0].body, "Foot");
  EXPECT_EQ(project.task.energy_weights.at("Foot"), 2.0);
  EXPECT_FALSE(renameBody(project, 1, "A"));
  EXPECT_FALSE(renameBody(project, 1, ""));
  EXPECT_TRUE(renameHinge(project, 0, "Ankle"));
  EXPECT_EQ(project.task.controlled_joints[0], "Ankle");
}

TEST(StructureEdits, RenamingAHingeKeepsItsOwnGeneRanges) {
  Project project;
  project.structure.bodies = {box("A", {}), box("B", {1, 0, 0})};
  std::string error;
  addHinge(project, 0, 1, error);
  const std::string old_name = project.structure.hinges[0].name;
  project.evolution.ga.joint_gene_ranges[old_name].amplitude_deg = {0.0, 20.0};
  EXPECT_TRUE(renameHinge(project, 0, "Ankle"));
  EXPECT_EQ(project.evolution.ga.joint_gene_ranges.count(old_name), 0u);
  ASSERT_EQ(project.evolution.ga.joint_gene_ranges.count("Ankle"), 1u);
  EXPECT_EQ(project.evolution.ga.joint_gene_ranges.at("Ankle").amplitude_deg, (GeneRange{0.0, 20.0}));
}

TEST(StructureEdits, RenamesAndDeletionsFollowIntoTheControllerFeetAndUprightChecks) {
  Project project;
  project.structure.bodies = {box("Torso", {}), box("Left", {1, 0, 0}), box("Right", {-1, 0, 0})};
  std::string error;
  addHinge(project, 0, 1, error);
  addHinge(project, 0, 2, error);
  const std::string left_hip = project.structure.hinges[0].name;
  const std::string right_hip = project.structure.hinges[1].name;
  Task& task = project.task;
  task.controller.mirrored = {{left_hip, right_hip}};
  task.controller.balance.body = "Torso";
  task.foot_bodies = {"Left", "Right"};
  UprightRequirement upright;
  upright.body = "Torso";
  task.upright = {upright};
  EXPECT_TRUE(renameHinge(project, 1, "RightHip"));
  EXPECT_EQ(task.controller.mirrored[0].right, "RightHip");
  EXPECT_TRUE(renameBody(project, 0, "Chest"));
  EXPECT_EQ(task.controller.balance.body, "Chest");
  EXPECT_EQ(task.upright[0].body, "Chest");
  EXPECT_TRUE(renameBody(project, 2, "RightFoot"));
  EXPECT_EQ(task.foot_bodies, (std::vector<std::string>{"Left", "RightFoot"}));
  deleteHinge(project, 0);  // the pair loses its left: the pair goes
  EXPECT_TRUE(task.controller.mirrored.empty());
  deleteBodies(project, {0, 2});
  EXPECT_EQ(task.foot_bodies, (std::vector<std::string>{"Left"}));
  EXPECT_TRUE(task.upright.empty());
  EXPECT_TRUE(task.controller.balance.body.empty());
}

TEST(StructureEdits, DeletingABodyRemovesWhatReferredToIt) {
  Project project;
  project.structure.bodies = {box("A", {}), box("B", {1, 0, 0}), box("C", {2, 0, 0})};
  std::string error;
  addHinge(project, 0, 1, error);
  addFixedJoint(project, 1, 2, error);
  KeyPose pose;
  pose.targets.push_back({"B", true, {}, {}, {}});
  pose.targets.push_back({"C", true, {}, {}, {}});
  project.task.key_poses.push_back(pose);
  deleteBodies(project, {1});
  EXPECT_EQ(project.structure.bodies.size(), 2u);
  EXPECT_TRUE(project.structure.hinges.empty());
  EXPECT_TRUE(project.structure.fixed_joints.empty());
  EXPECT_TRUE(project.task.controlled_joints.empty());
  ASSERT_EQ(project.task.key_poses[0].targets.size(), 1u);
  EXPECT_EQ(project.task.key_poses[0].targets[0].body, "C");
}

TEST(StructureEdits, DuplicateCopiesBodiesAndTheJointsBetweenThem) {
  Project project;
  project.structure.bodies = {box("A", {}), box("B", {1, 0, 0})};
  std::string error;
  addHinge(project, 0, 1, error);
  auto copies = duplicateBodies(project, {0, 1});
  ASSERT_EQ(copies.size(), 2u);
  EXPECT_EQ(project.structure.bodies[copies[0]].name, "A_copy1");
  ASSERT_EQ(project.structure.hinges.size(), 2u);
  EXPECT_EQ(project.structure.hinges[1].body0, "A_copy1");
  EXPECT_EQ(project.structure.hinges[1].body1, "B_copy1");
  EXPECT_GT(project.structure.bodies[copies[0]].position.z, 0.0);
  EXPECT_EQ(project.task.controlled_joints.size(), 2u);
}

TEST(StructureEdits, MirroredNamesSwapSides) {
  EXPECT_EQ(mirroredName("LeftArm"), "RightArm");
  EXPECT_EQ(mirroredName("right_leg"), "left_leg");
  EXPECT_EQ(mirroredName("UPPER_LEFT"), "UPPER_RIGHT");
  EXPECT_EQ(mirroredName("LArm"), "RArm");
  EXPECT_EQ(mirroredName("Arm_L"), "Arm_R");
  EXPECT_EQ(mirroredName("l_thigh"), "r_thigh");
  EXPECT_EQ(mirroredName("LegL"), "LegR");
  EXPECT_EQ(mirroredName("ArmR"), "ArmL");
  EXPECT_EQ(mirroredName("Hand2L"), "Hand2R");
  EXPECT_EQ(mirroredName("BALL"), "BALL");  // all capitals: no camel-case side
  EXPECT_EQ(mirroredName("Pearl"), "Pearl");
  EXPECT_EQ(mirroredName("Leg"), "Leg");
  EXPECT_EQ(mirroredName("Torso"), "Torso");
  EXPECT_EQ(mirroredName("Root"), "Root");
}

TEST(StructureEdits, MirrorCreatesTheOtherSideThroughXZero) {
  Project project;
  Body torso = box("Torso", {0, 2, 0});
  Body arm = box("LeftArm", {1.5, 2, 0.25});
  arm.orientation = {30.0, {0, 0, 1}};
  project.structure.bodies = {torso, arm};
  std::string error;
  addHinge(project, 0, 1, error);
  project.structure.hinges[0].name = "LeftShoulder";
  project.structure.hinges[0].anchor = {1.0, 2.0, 0.25};
  project.structure.hinges[0].axis = {0, 0, 1};
  project.task.controlled_joints = {"LeftShoulder"};
  auto mirrored = mirrorBodies(project, {1});
  ASSERT_EQ(mirrored.size(), 1u);
  const Body& right = project.structure.bodies[mirrored[0]];
  EXPECT_EQ(right.name, "RightArm");
  EXPECT_DOUBLE_EQ(right.position.x, -1.5);
  EXPECT_DOUBLE_EQ(right.position.z, 0.25);
  EXPECT_DOUBLE_EQ(right.orientation.axis.z, -1.0);  // the reflected rotation turns the other way
  ASSERT_EQ(project.structure.hinges.size(), 2u);
  const HingeJoint& shoulder = project.structure.hinges[1];
  EXPECT_EQ(shoulder.name, "RightShoulder");
  EXPECT_EQ(shoulder.body0, "Torso");
  EXPECT_EQ(shoulder.body1, "RightArm");
  EXPECT_DOUBLE_EQ(shoulder.anchor.x, -1.0);
  EXPECT_EQ(project.task.controlled_joints.size(), 2u);
  // Mirroring again updates the existing counterpart instead of adding a third arm.
  project.structure.bodies[1].position.y = 3.0;
  mirrorBodies(project, {1});
  EXPECT_EQ(project.structure.bodies.size(), 3u);
  EXPECT_DOUBLE_EQ(project.structure.bodies[2].position.y, 3.0);
  EXPECT_EQ(project.structure.hinges.size(), 2u);
}

TEST(StructureEdits, CentreOfMassIsMassWeighted) {
  Structure structure;
  Body a = box("A", {0, 0, 0});
  a.mass = 3.0;
  Body b = box("B", {4, 0, 0});
  b.mass = 1.0;
  structure.bodies = {a, b};
  EXPECT_DOUBLE_EQ(centreOfMass(structure).x, 1.0);
}

}  // namespace
}  // namespace gac::editor
