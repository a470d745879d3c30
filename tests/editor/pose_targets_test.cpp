#include "editor/edit/pose_targets.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

Project twoBodies() {
  Project project;
  Body a;
  a.name = "A";
  a.position = {0, 1, 0};
  Body b;
  b.name = "B";
  b.position = {2, 1, 0};
  project.structure.bodies = {a, b};
  return project;
}

TEST(PoseTargets, KeyPosesStaySortedAndSameTimeIsReused) {
  Task task;
  EXPECT_EQ(addKeyPose(task, 2.0), 0u);
  EXPECT_EQ(addKeyPose(task, 1.0), 0u);
  EXPECT_EQ(addKeyPose(task, 3.0), 2u);
  EXPECT_EQ(addKeyPose(task, 2.0), 1u);
  // At 0 s a key-pose cannot be: halfway to the first one (or to the end when there is none).
  EXPECT_DOUBLE_EQ(newKeyPoseTime(task, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(newKeyPoseTime(task, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(newKeyPoseTime(Task{}, 0.0), Task{}.duration() * 0.5);
  ASSERT_EQ(task.key_poses.size(), 3u);
  EXPECT_DOUBLE_EQ(task.key_poses[1].time, 2.0);
}

TEST(PoseTargets, FinalPoseTargetsAreThePositionGoals) {
  Project project = twoBodies();
  PoseRef final_pose{PoseRef::Kind::Final, 0};
  EXPECT_FALSE(findPoseTarget(project, final_pose, "B"));
  PoseTarget target = ensurePoseTarget(project, final_pose, "B");
  setTargetWorldPosition(project, target, {5, 1, 3});
  ASSERT_EQ(project.task.body_position_goals.size(), 1u);
  const PositionGoal& goal = project.task.body_position_goals[0];
  EXPECT_EQ(goal.body, "B");
  EXPECT_TRUE(goal.absolute);
  EXPECT_DOUBLE_EQ(goal.target.x, 5.0);
  EXPECT_DOUBLE_EQ(goal.tolerance.x, kDefaultTolerance);
  EXPECT_EQ(poseTargetBodies(project, final_pose), std::vector<std::string>{"B"});
  EXPECT_DOUBLE_EQ(poseTime(project.task, final_pose), project.task.duration());
}

TEST(PoseTargets, MovementTargetsStoreTheDifferenceFromTheStart) {
  Project project = twoBodies();
  std::size_t index = addKeyPose(project.task, 1.0);
  PoseRef pose{PoseRef::Kind::KeyPose, index};
  PoseTarget target = ensurePoseTarget(project, pose, "B");
  *target.absolute = false;
  setTargetWorldPosition(project, target, {3, 2, 0});
  EXPECT_DOUBLE_EQ(project.task.key_poses[0].targets[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(project.task.key_poses[0].targets[0].position.y, 1.0);
  EXPECT_DOUBLE_EQ(targetWorldPosition(project, target).x, 3.0);
}

TEST(PoseTargets, TheComTargetOfTheFinalPoseIsTheComGoal) {
  Project project = twoBodies();
  PoseRef final_pose{PoseRef::Kind::Final, 0};
  PoseTarget com = ensurePoseTarget(project, final_pose, "");
  EXPECT_TRUE(project.task.com_position_controlled);
  EXPECT_DOUBLE_EQ(com.position->x, 1.0);  // the start COM of two equal masses
  EXPECT_TRUE(removePoseTarget(project, final_pose, ""));
  EXPECT_FALSE(project.task.com_position_controlled);
}

}  // namespace
}  // namespace gac::editor
