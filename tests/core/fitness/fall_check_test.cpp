// The fall check: upright requirements, only feet touching the ground, and ending a fallen
// animation early with the checks it would still have failed.

#include <gtest/gtest.h>

#include <cmath>

#include "core/fitness/valuation.hpp"
#include "tests/core/fitness/valuation_test_helpers.hpp"

namespace gac::fitness {
namespace {

using testing::positionGoal;
using testing::termOf;

// Body 0 "torso" walks +Z at 1 unit/s; it tips over (up axis toward +Z) by `tilt_deg` from
// `fall_time` on, and body 1 "hand" touches the ground from `touch_time` on. Samples every 0.1 s.
std::vector<PoseSample> walkThenFall(double fall_time, double tilt_deg, double touch_time = 1e9) {
  auto samples = testing::makeTrajectory(
      5.0, 0.1, 2, [](std::size_t b, double t) { return Vec3{0.0, b == 0 ? 5.0 : 3.0, t}; },
      [](std::size_t, double) { return Vec3{0.0, 0.0, 1.0}; });
  for (auto& sample : samples) {
    const double tilt = sample.time + 1e-9 >= fall_time ? tilt_deg * M_PI / 180.0 : 0.0;
    sample.body_up_axes = {Vec3{0.0, std::cos(tilt), std::sin(tilt)}, Vec3{0.0, 1.0, 0.0}};
    sample.ground_contact = {0, static_cast<std::uint8_t>(sample.time + 1e-9 >= touch_time ? 1 : 0)};
  }
  return samples;
}

Task walkTask() {
  Task task;
  task.body_position_goals = {positionGoal("torso", {0.0, 0.0, 10.0})};
  task.foot_bodies = {"torso"};
  task.upright = {UprightRequirement{"torso", 30.0, 0.0, {}}};
  return task;
}

ValuationPlan planFor(const Task& task) { return testing::compiledPlan(task, {"torso", "hand"}); }

TEST(FallCheck, ATaskWithoutOneHasNoFallTerm) {
  Task task = walkTask();
  task.upright.clear();
  EXPECT_FALSE(planFor(task).fall_penalty_term.has_value());
  // Hand-built samples without up axes are fine then.
  auto plan = ValuationPlan::compile(task, {"torso"});
  ASSERT_TRUE(plan.ok()) << plan.diagnostics().toString();
  const Valuation valuation = valueTrajectory(plan.value(), testing::walkForward(1.0));
  EXPECT_EQ(valuation.fall_violations, 0);
}

TEST(FallCheck, AdditiveCountsEveryCheckAtWhichTheBodyLeansTooFar) {
  const ValuationPlan plan = planFor(walkTask());
  const Valuation upright = valueTrajectory(plan, walkThenFall(99.0, 40.0));
  EXPECT_EQ(upright.fall_violations, 0);
  EXPECT_FALSE(upright.fell_at.has_value());
  // 29 degrees is allowed, 31 is not.
  EXPECT_EQ(valueTrajectory(plan, walkThenFall(0.0, 29.0)).fall_violations, 0);
  const Valuation leaning = valueTrajectory(plan, walkThenFall(3.0, 31.0));
  // Checks at 3.0, 3.1, ..., 5.0: 21 (the end's check coincides with the one at 5.0).
  EXPECT_EQ(leaning.fall_violations, 21);
  ASSERT_TRUE(leaning.fell_at.has_value());
  EXPECT_NEAR(*leaning.fell_at, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(termOf(plan, leaning, "fall_penalty"), 21.0);
  EXPECT_DOUBLE_EQ(leaning.end_time, 5.0);  // Additive without an early end runs on
}

TEST(FallCheck, EndingWhenFallenScoresTheChecksLeftAndTheGoalWhereItFell) {
  Task task = walkTask();
  const Valuation full = valueTrajectory(planFor(task), walkThenFall(3.0, 60.0));
  task.end_when_fallen = true;
  const ValuationPlan plan = planFor(task);
  const Valuation ended = valueTrajectory(plan, walkThenFall(3.0, 60.0));
  // The same count a full run gives (it stays down), for 60 % of the physics.
  EXPECT_EQ(ended.fall_violations, full.fall_violations);
  EXPECT_NEAR(ended.end_time, 3.0, 1e-9);
  EXPECT_FALSE(ended.aborted);
  // The goal is measured where it fell: 3 units of 10 covered.
  EXPECT_NEAR(termOf(plan, ended, "position:torso"), 0.7, 1e-9);
  ASSERT_TRUE(ended.final_error_percent.has_value());
  EXPECT_NEAR(*ended.final_error_percent, 70.0, 1e-9);
  // Falling later is better than falling earlier.
  EXPECT_LT(valueTrajectory(plan, walkThenFall(4.0, 60.0)).fitness, ended.fitness);
}

TEST(FallCheck, FallenChecksWeighTheirOwnPenaltyNotThePathOne) {
  Task task = walkTask();
  task.end_when_fallen = true;
  task.penalty_per_violation = 5.0;
  task.fall_penalty_per_violation = 0.02;
  const ValuationPlan plan = planFor(task);
  const Valuation fell = valueTrajectory(plan, walkThenFall(4.0, 60.0));
  EXPECT_EQ(fell.fall_violations, 11);  // 4.0, 4.1, ..., 5.0
  EXPECT_NEAR(termOf(plan, fell, "fall_penalty"), 11 * 0.02, 1e-12);
  // Walking 4 units and falling then ranks ahead of standing still (error 1.0), as it should
  // when a fall at the start costs what standing still costs.
  EXPECT_LT(fell.fitness, 1.0);
}

TEST(FallCheck, OnlyFeetMayTouchTheGround) {
  Task task = walkTask();
  task.upright.clear();
  task.only_feet_touch_ground = true;
  const ValuationPlan plan = planFor(task);
  ASSERT_TRUE(plan.fall_penalty_term.has_value());
  EXPECT_EQ(valueTrajectory(plan, walkThenFall(99.0, 0.0, 99.0)).fall_violations, 0);
  EXPECT_EQ(valueTrajectory(plan, walkThenFall(99.0, 0.0, 4.5)).fall_violations, 6);  // 4.5 .. 5.0
}

TEST(FallCheck, MinHeightCounts) {
  Task task = walkTask();
  task.upright = {UprightRequirement{"hand", 90.0, 3.5, {}}};  // the hand is at 3.0
  EXPECT_EQ(valueTrajectory(planFor(task), walkThenFall(99.0, 0.0)).fall_violations, 50);  // 0.1 .. 5.0
}

TEST(FallCheck, AbortModeAbortsAtTheFirstFall) {
  Task task = walkTask();
  task.penalty_mode = PenaltyMode::Abort;
  const ValuationPlan plan = planFor(task);
  const Valuation valuation = valueTrajectory(plan, walkThenFall(2.0, 45.0));
  EXPECT_TRUE(valuation.aborted);
  EXPECT_NEAR(valuation.end_time, 2.0, 1e-9);
  EXPECT_NEAR(termOf(plan, valuation, "fall_penalty"), kAbortPenalty * 1.6, 1e-3);
}

TEST(FallCheck, PlanRejectsAnUprightBodyTheWorldLacks) {
  // The requirement's values are validation's (core/model/validation); the plan resolves names.
  Task task = walkTask();
  task.upright = {UprightRequirement{"nobody", 30.0, 0.0, {}}};
  EXPECT_FALSE(ValuationPlan::compile(task, {"torso", "hand"}).ok());
}

}  // namespace
}  // namespace gac::fitness
