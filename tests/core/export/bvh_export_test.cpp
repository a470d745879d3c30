#include "core/export/bvh_export.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/vec_math.hpp"
#include "tests/core/export/bvh_reader.hpp"
#include "tests/core/export/export_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::exports {
namespace {

using test::forwardKinematics;
using test::parseBvh;

/// Where body `b`'s BVH joint turns, in the body's frame: its hinge pivot, else its origin.
Vec3 jointOriginInBody(const sim::Model& model, int b) {
  const sim::ModelBody& body = model.bodies[static_cast<std::size_t>(b)];
  for (const sim::ModelGroup& group : model.groups)
    for (const sim::ModelLink& link : group.links)
      if (link.body == b && link.hinge >= 0)
        return rotate(conjugate(body.orientation), model.hinges[static_cast<std::size_t>(link.hinge)].anchor - body.position);
  return {};
}

/// The angle (radians) of the turn from `a` to `b`; atan2 stays exact for tiny turns
/// (acos of a dot product does not, with float quaternions a little off unit length).
double angleBetween(const Quat& a, const Quat& b) {
  const Quat d = conjugate(a) * b;
  return 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
}

/// Parses the BVH of `animation` back and checks, in every frame, every joint's origin
/// (pivot) and every body's frame position and orientation against the trajectory.
void checkRoundTrip(const test::RecordedAnimation& animation, double unit_scale) {
  const sim::Model& model = animation.model();
  const sim::Trajectory& trajectory = animation.trajectory();
  const BvhFile file = formatBvh(animation.project.structure, model, trajectory, {unit_scale});
  const test::BvhData bvh = parseBvh(file.text);
  const std::vector<std::size_t> frames = evenlySpacedFrames(trajectory);
  ASSERT_EQ(bvh.frame_count, static_cast<int>(frames.size()));
  ASSERT_EQ(file.frames, bvh.frame_count);
  EXPECT_NEAR(bvh.frame_time, 1.0 / trajectory.rate, 1e-6);
  // Every body of the character is a joint named after it.
  std::vector<int> joint_of(model.bodies.size(), -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) joint_of[b] = bvh.findJoint(model.bodies[b].name);
  const sim::SimFrame& start = trajectory.frames[frames.front()];
  const std::vector<test::JointPose> rest = forwardKinematics(bvh, 0);
  double worst_origin = 0.0, worst_body = 0.0, worst_angle = 0.0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const sim::SimFrame& frame = trajectory.frames[frames[k]];
    const std::vector<test::JointPose> poses = forwardKinematics(bvh, static_cast<int>(k));
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const int j = joint_of[b];
      if (j < 0) continue;
      const test::JointPose& pose = poses[static_cast<std::size_t>(j)];
      const Vec3 origin = (1.0 / unit_scale) * pose.origin;
      const Vec3 expected_origin = frame.positions[b] + rotate(frame.orientations[b], jointOriginInBody(model, static_cast<int>(b)));
      worst_origin = std::max(worst_origin, length(origin - expected_origin));
      // The body frame hangs rigidly off its joint: where it was at the start, turned.
      const Vec3 rest_origin = (1.0 / unit_scale) * rest[static_cast<std::size_t>(j)].origin;
      const Vec3 body = origin + rotate(pose.rotation, start.positions[b] - rest_origin);
      worst_body = std::max(worst_body, length(body - frame.positions[b]));
      worst_angle = std::max(worst_angle, angleBetween(pose.rotation * start.orientations[b], frame.orientations[b]));
    }
  }
  EXPECT_LT(worst_origin, 1e-3);
  EXPECT_LT(worst_body, 1e-3);
  EXPECT_LT(worst_angle, 1e-4);  // radians
}

TEST(BvhExport, SevenDofRoundTripsWithinAMillimetreOfTheTrajectory) {
  const auto animation = test::recordProject(test::loadSample("7dof"), 11);
  ASSERT_FALSE(animation.recording.blew_up);
  checkRoundTrip(animation, 1.0);
}

TEST(BvhExport, HumanoidRoundTripsWithAUnitScale) {
  const auto animation = test::recordProject(test::loadSample("15dof-humanoid"), 5, {30.0, 2.0});
  checkRoundTrip(animation, 0.25);
}

TEST(BvhExport, HierarchyFollowsTheMultibodyTree) {
  const auto animation = test::recordProject(sim::test::walker(), 3, {60.0, 1.0});
  const sim::Model& model = animation.model();
  const BvhFile file = formatBvh(animation.project.structure, model, animation.trajectory());
  const test::BvhData bvh = parseBvh(file.text);
  ASSERT_EQ(bvh.joints.size(), model.bodies.size());
  EXPECT_TRUE(file.left_out.empty());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const int j = bvh.findJoint(model.bodies[b].name);
    ASSERT_GE(j, 0) << model.bodies[b].name;
    const test::BvhJoint& joint = bvh.joints[static_cast<std::size_t>(j)];
    if (static_cast<int>(b) == model.groups[0].root_body) {
      EXPECT_EQ(joint.parent, -1);
      EXPECT_EQ(joint.channels.size(), 6u);
      EXPECT_EQ(joint.channels[0], "Xposition");
      continue;
    }
    const std::string name = model.bodies[b].name;
    const bool welded = name.find("foot") != std::string::npos;  // the walker's feet are welded on
    EXPECT_EQ(joint.channels.size(), welded ? 0u : 3u) << name;
    if (!welded) {
      EXPECT_EQ(joint.channels[0], "Zrotation");
    }
    // Hinge children sit at their hinge's pivot: the hip's offset from the torso's origin.
    if (name == "left_thigh") {
      EXPECT_NEAR(joint.offset.x, -0.3, 1e-6);
      EXPECT_NEAR(joint.offset.y, 1.95 - 2.6, 1e-6);
    }
    EXPECT_EQ(joint.has_end_site, welded) << name;  // the feet are the leaves
  }
  checkRoundTrip(animation, 1.0);
}

TEST(BvhExport, LooseBodiesAreLeftOutWithAWarning) {
  const auto animation = test::recordProject(test::loadSample("7dof-ball-kick"), 2, {60.0, 1.0});
  const BvhFile file = formatBvh(animation.project.structure, animation.model(), animation.trajectory());
  ASSERT_FALSE(file.left_out.empty());
  EXPECT_EQ(parseBvh(file.text).findJoint(file.left_out.front()), -1);
  checkRoundTrip(animation, 1.0);
}

TEST(BvhExport, OnlyEvenlySpacedFramesAreWritten) {
  // 0.51 s at 10 fps: frames at 0, 0.1, ... 0.5 and the last instant 0.51, which BVH cannot hold.
  const auto animation = test::recordProject(sim::test::twoBodyHinge(), 4, {10.0, 0.51});
  ASSERT_EQ(animation.trajectory().frames.size(), 7u);
  const test::BvhData bvh = parseBvh(formatBvh(animation.project.structure, animation.model(), animation.trajectory()).text);
  EXPECT_EQ(bvh.frame_count, 6);
  EXPECT_NEAR(bvh.frame_time, 0.1, 1e-9);
}

}  // namespace
}  // namespace gac::exports
