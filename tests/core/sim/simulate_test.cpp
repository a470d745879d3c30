// Evaluation reports: blow-ups, ground contacts, joint-limit violations, trajectories.

#include "core/sim/simulate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sim/compile.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

using ::testing::HasSubstr;

using test::compiled;

bool allFinite(const SimFrame& frame) {
  for (std::size_t b = 0; b < frame.positions.size(); ++b) {
    const Vec3& p = frame.positions[b];
    const Vec3& v = frame.linear_velocities[b];
    if (!std::isfinite(p.x + p.y + p.z + v.x + v.y + v.z + frame.orientations[b].w)) return false;
  }
  return std::isfinite(frame.total_kinetic_energy);
}

TEST(Simulate, AbsurdForcesOnATinyBodyBlowUpCleanly) {
  Project project = test::twoBodyHinge(true, 1000.0, 1e-6);
  project.scene.gravity = {0, -9.81, 0};
  project.scene.has_ground = true;
  project.structure.bodies[0].position = {-3, 5, 0};
  project.structure.bodies[0].half_extents = {2.9, 0.2, 0.2};
  project.structure.bodies[1].position = {3, 5, 0};
  project.structure.bodies[1].half_extents = {2.9, 0.2, 0.2};
  project.structure.hinges[0].anchor = {0, 5, 0};
  project.structure.hinges[0].max_force = 1e12;
  project.evolution.ga.gene_ranges.amplitude_deg = {3000, 3000};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {100, 100};
  const Model model = compiled(project);
  SimState state(model);
  const SimResult result = simulate(model, std::vector<double>{1, 1, 1}, state);
  EXPECT_TRUE(result.blew_up);
  EXPECT_THAT(result.blow_up_reason, HasSubstr("body \"right\" moves at"));
  EXPECT_TRUE(allFinite(result.final_frame));
  EXPECT_LT(result.steps, 480);
  EXPECT_TRUE(std::isfinite(result.max_joint_limit_violation_deg));
}

TEST(Simulate, NonFiniteFramesCountAsBlowUps) {
  const Model model = compiled(test::twoBodyHinge());
  SimState state(model);
  SimFrame frame;
  state.fillFrame(frame);
  EXPECT_EQ(findBlowUp(model, frame), "");
  frame.linear_velocities[1].y = std::nan("");
  EXPECT_THAT(findBlowUp(model, frame), HasSubstr("body \"right\" has a non-finite position or velocity"));
}

TEST(Simulate, CalmMotionDoesNotBlowUp) {
  const Model model = compiled(test::walker());
  SimState state(model);
  const SimResult result = simulate(model, std::vector<double>(model.genomeLength(), 0.5), state);
  EXPECT_FALSE(result.blew_up) << result.blow_up_reason;
  EXPECT_TRUE(result.blow_up_reason.empty());
}

TEST(Simulate, CountsTicksWithNonFootBodiesOnTheGround) {
  Project project = test::twoBodyHinge();
  project.scene.gravity = {0, -9.81, 0};
  project.scene.has_ground = true;
  for (Body& body : project.structure.bodies) body.position.y = 0.2;  // lying on the ground
  project.structure.hinges[0].anchor.y = 0.2;
  project.task.time_steps = {1.0};
  const std::vector<double> still{0, 0, 0};
  {
    const Model model = compiled(project);
    SimState state(model);
    const SimResult result = simulate(model, still, state);
    EXPECT_EQ(result.non_foot_ground_contacts, 30);  // every tick after the first step
    EXPECT_TRUE(result.final_frame.ground_contact[0]);
    EXPECT_NEAR(result.final_frame.positions[0].y, 0.2, 0.01);  // resting, not sinking
  }
  project.task.foot_bodies = {"left", "right"};
  const Model model = compiled(project);
  SimState state(model);
  EXPECT_EQ(simulate(model, still, state).non_foot_ground_contacts, 0);
}

TEST(Simulate, ReportsJointLimitViolationInDegrees) {
  Project project = test::twoBodyHinge();
  project.structure.hinges[0].limit_low_deg = -5;
  project.structure.hinges[0].limit_high_deg = 5;
  project.structure.hinges[0].max_force = 5000;  // far more than the limit should ever yield to
  project.evolution.ga.gene_ranges.amplitude_deg = {90, 90};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {6, 6};
  const Model model = compiled(project);
  SimState state(model);
  const SimResult result = simulate(model, std::vector<double>{1, 1, 0}, state);
  EXPECT_GT(result.max_joint_limit_violation_deg, 0.0);  // the solver's limit is slightly soft
  EXPECT_LT(result.max_joint_limit_violation_deg, 3.0);
  EXPECT_NEAR(std::abs(result.final_frame.joint_angles[0]) * 180 / 3.14159265, 5.0, 0.5);
}

TEST(Simulate, RecordsTheTrajectoryAtThePlaybackRate) {
  const Model model = compiled(test::walker());
  SimState state(model);
  SimOptions options;
  options.record_trajectory = true;
  options.seconds = 1.0;
  const SimResult result = simulate(model, std::vector<double>(model.genomeLength(), 0.5), state, options);
  ASSERT_TRUE(result.trajectory.has_value());
  const Trajectory& trajectory = *result.trajectory;
  EXPECT_EQ(trajectory.rate, 60.0);
  ASSERT_EQ(trajectory.frames.size(), 61u);
  for (std::size_t k = 0; k < trajectory.frames.size(); ++k) EXPECT_NEAR(trajectory.frames[k].time, k / 60.0, 1e-9);
  EXPECT_EQ(trajectory.body_names[0], "torso");
  EXPECT_EQ(trajectory.frames.back().positions[0], result.final_frame.positions[0]);
  EXPECT_EQ(trajectory.frames[0].positions[0].y, 2.6f);  // the initial pose, in Bullet's floats
}

}  // namespace
}  // namespace gac::sim
