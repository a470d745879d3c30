#include "core/fitness/valuation.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tests/core/fitness/valuation_test_helpers.hpp"

namespace gac::fitness {
namespace {

using testing::compiledPlan;
using testing::keyPose;
using testing::keyTarget;
using testing::makeTrajectory;
using testing::positionGoal;
using testing::termOf;
using testing::velocityGoal;
using testing::walkForward;

const std::vector<std::string> kOneBody = {"ball"};

Task forwardTask(double distance) {
  Task task;  // 5 s, standard distance 10
  task.body_position_goals.push_back(positionGoal("ball", {0.0, 0.0, distance}));
  return task;
}

TEST(Valuation, RelativeGoalErrorIsTheDistanceFromStartPlusMovementOverTheStandardDistance) {
  const auto plan = compiledPlan(forwardTask(10.0), kOneBody);
  const Valuation v = valueTrajectory(plan, walkForward(1.5));  // ends at z = 7.5
  EXPECT_DOUBLE_EQ(termOf(plan, v, "position:ball"), 2.5 / 10.0);
  EXPECT_DOUBLE_EQ(v.fitness, 0.25);
  EXPECT_FALSE(v.blew_up);
  EXPECT_FALSE(v.aborted);
  EXPECT_DOUBLE_EQ(v.end_time, 5.0);
}

TEST(Valuation, AbsoluteGoalIgnoresTheStartPosition) {
  Task task;
  task.body_position_goals.push_back(positionGoal("ball", {0.0, 1.0, 10.0}, true));
  const auto plan = compiledPlan(task, kOneBody);
  auto samples = makeTrajectory(
      5.0, 0.1, 1, [](std::size_t, double t) { return Vec3{3.0, 1.0, 4.0 + t}; },
      [](std::size_t, double) { return Vec3{0, 0, 1}; });  // ends at (3, 1, 9)
  EXPECT_DOUBLE_EQ(termOf(plan, valueTrajectory(plan, samples), "position:ball"), std::sqrt(9.0 + 1.0) / 10.0);
}

TEST(Valuation, UnusedAxesDoNotCount) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].target.x = 4.0;
  task.body_position_goals[0].use = {false, true, true};
  const auto plan = compiledPlan(task, kOneBody);
  EXPECT_DOUBLE_EQ(valueTrajectory(plan, walkForward(2.0)).fitness, 0.0);
}

TEST(Valuation, PositionGoalToleranceBoxGivesZeroInsideAndTheDistanceToTheBoxOutside) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].tolerance = {0.0, 0.0, 1.0};
  const auto plan = compiledPlan(task, kOneBody);
  EXPECT_DOUBLE_EQ(valueTrajectory(plan, walkForward(1.9)).fitness, 0.0);                 // z = 9.5
  EXPECT_NEAR(valueTrajectory(plan, walkForward(1.5)).fitness, (2.5 - 1.0) / 10.0, 1e-12);  // z = 7.5
}

TEST(Valuation, ComGoalUsesTheCentreOfMass) {
  Task task;
  task.com_position_controlled = true;
  task.com_position_goal.target = {0.0, 0.0, 10.0};
  const auto plan = compiledPlan(task, {"left", "right"});
  // Left walks 8, right 12: their mean walks 10.
  auto samples = makeTrajectory(
      5.0, 0.1, 2, [](std::size_t b, double t) { return Vec3{b * 1.0, 1.0, (b == 0 ? 1.6 : 2.4) * t}; },
      [](std::size_t b, double) { return Vec3{0, 0, b == 0 ? 1.6 : 2.4}; });
  EXPECT_NEAR(valueTrajectory(plan, samples).fitness, 0.0, 1e-12);
}

TEST(Valuation, IntermediateKeyPoseIsMeasuredAtItsTimeInterpolatedBetweenSamples) {
  Task task;
  task.key_poses.push_back(
      keyPose(1.25, {keyTarget("ball", {0, 1, 3.0}, true)}));
  const auto plan = compiledPlan(task, kOneBody);
  // Sampled every 0.5 s, z = 2t: at 1.25 s the ball is at z = 2.5, half a unit short.
  const Valuation v = valueTrajectory(plan, walkForward(2.0, 5.0, 0.5));
  EXPECT_NEAR(termOf(plan, v, "keypose[0]@1.25:ball"), 0.5 / 10.0, 1e-12);
  EXPECT_FALSE(v.final_error_percent.has_value());  // no final targets
}

TEST(Valuation, KeyPoseToleranceBoxAndRelativeTargets) {
  Task task;
  KeyPoseTarget target = keyTarget("ball", {0.0, 0.0, 5.0}, false);
  target.tolerance = {0.1, 0.1, 0.4};
  task.key_poses.push_back(keyPose(2.0, {target}));
  const auto plan = compiledPlan(task, kOneBody);
  // Start z = 0; at 2 s z = 4.8 (inside 5 +- 0.4) or 4.0 (0.6 outside the box).
  EXPECT_DOUBLE_EQ(valueTrajectory(plan, walkForward(2.4)).fitness, 0.0);
  EXPECT_NEAR(valueTrajectory(plan, walkForward(2.0)).fitness, 0.6 / 10.0, 1e-12);
}

TEST(Valuation, KeyPoseAtTheEndIsTheFinalPose) {
  Task task;
  task.key_poses.push_back(
      keyPose(5.0, {keyTarget("ball", {0, 0, 10}, false)}));
  const auto plan = compiledPlan(task, kOneBody);
  const Valuation v = valueTrajectory(plan, walkForward(1.8));  // 9 of 10
  EXPECT_NEAR(v.fitness, 0.1, 1e-12);
  ASSERT_TRUE(v.final_error_percent.has_value());
  EXPECT_NEAR(*v.final_error_percent, 10.0, 1e-9);
}

TEST(Valuation, FinalErrorPercentIsTheErrorOverTheDistanceToCover) {
  Task task = forwardTask(10.0);
  task.body_position_goals.push_back(positionGoal("ball", {0.0, 0.0, 10.0}));
  const auto plan = compiledPlan(task, kOneBody);
  const Valuation v = valueTrajectory(plan, walkForward(1.99));  // 9.95: 0.05 short on each goal
  ASSERT_TRUE(v.final_error_percent.has_value());
  EXPECT_NEAR(*v.final_error_percent, 100.0 * 0.1 / 20.0, 1e-9);
}

TEST(Valuation, FinalErrorPercentOfStayingPutIsOverTheStandardDistance) {
  const auto plan = compiledPlan(forwardTask(0.0), kOneBody);
  const Valuation v = valueTrajectory(plan, walkForward(0.1));  // drifted 0.5
  EXPECT_NEAR(*v.final_error_percent, 100.0 * 0.5 / 10.0, 1e-9);
}

// A ball that walks on course and falls (y drops by 2) at `fall_time`.
std::vector<PoseSample> walkAndFall(double fall_time) {
  return makeTrajectory(
      5.0, 0.1, 1, [=](std::size_t, double t) { return Vec3{0.0, t >= fall_time - 1e-9 ? -1.0 : 1.0, 2.0 * t}; },
      [](std::size_t, double) { return Vec3{0, 0, 2}; });
}

Task limitedTask(PenaltyMode mode) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].max_distance = {0.0, 1.0, 0.0};  // may not leave the path by 1 in y
  task.penalty_mode = mode;
  task.penalty_check_interval = 0.5;
  task.penalty_per_violation = 2.0;
  return task;
}

TEST(Valuation, AdditivePenaltyCountsEveryViolatedCheckSoEarlierFallersGetMore) {
  const auto plan = compiledPlan(limitedTask(PenaltyMode::Additive), kOneBody);
  const Valuation on_course = valueTrajectory(plan, walkForward(2.0));
  const Valuation late = valueTrajectory(plan, walkAndFall(4.0));
  const Valuation early = valueTrajectory(plan, walkAndFall(1.0));
  EXPECT_EQ(on_course.path_violations, 0);
  // Checks at 0.5, 1.0, ..., 5.0: falling at 4 violates 4.0, 4.5, 5.0; at 1 violates 1.0..5.0.
  EXPECT_EQ(late.path_violations, 3);
  EXPECT_EQ(early.path_violations, 9);
  EXPECT_DOUBLE_EQ(termOf(plan, late, "path_penalty"), 6.0);
  EXPECT_DOUBLE_EQ(termOf(plan, early, "path_penalty"), 18.0);
  EXPECT_FALSE(early.aborted);
  EXPECT_DOUBLE_EQ(early.end_time, 5.0);  // the animation carries on
  EXPECT_LT(on_course.fitness, late.fitness);
  EXPECT_LT(late.fitness, early.fitness);
}

TEST(Valuation, AbortStopsAtTheFirstViolationAndStillRanksByHowLongItLasted) {
  const auto plan = compiledPlan(limitedTask(PenaltyMode::Abort), kOneBody);
  // The run tells the simulation to stop at the first violated check.
  ValuationRun run(plan);
  const auto samples = walkAndFall(1.0);
  std::size_t observed = 0;
  while (observed < samples.size() && run.observe(samples[observed])) ++observed;
  EXPECT_EQ(samples[observed].time, 1.0);
  const Valuation stopped = run.finish(samples[observed], false);
  EXPECT_TRUE(stopped.aborted);
  EXPECT_DOUBLE_EQ(stopped.end_time, 1.0);
  EXPECT_DOUBLE_EQ(termOf(plan, stopped, "path_penalty"), kAbortPenalty + 0.8 * kAbortPenalty);

  const Valuation late = valueTrajectory(plan, walkAndFall(4.0));
  const Valuation on_course = valueTrajectory(plan, walkForward(1.0));  // far from the goal, but upright
  EXPECT_DOUBLE_EQ(termOf(plan, late, "path_penalty"), kAbortPenalty + 0.2 * kAbortPenalty);
  EXPECT_LT(on_course.fitness, late.fitness);
  EXPECT_LT(late.fitness, stopped.fitness);
  EXPECT_LT(stopped.fitness, kBlowUpFitness);
}

TEST(Valuation, OnlyAtEndLimitsIgnoreTheMotion) {
  Task task = limitedTask(PenaltyMode::Additive);
  task.body_position_goals[0].control_only_at_end = {false, true, false};
  const auto plan = compiledPlan(task, kOneBody);
  // Dips between 1 and 3 s and comes back: nothing. Falls at 4 s: one violation, at the end.
  auto dip = makeTrajectory(
      5.0, 0.1, 1, [](std::size_t, double t) { return Vec3{0.0, (t > 1.0 && t < 3.0) ? -2.0 : 1.0, 2.0 * t}; },
      [](std::size_t, double) { return Vec3{0, 0, 2}; });
  EXPECT_EQ(valueTrajectory(plan, dip).path_violations, 0);
  EXPECT_EQ(valueTrajectory(plan, walkAndFall(4.0)).path_violations, 1);
}

TEST(Valuation, NotAccurateAxesAreNotCheckedAndAreExactAnywhereWithinTheLimit) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].max_distance = {0.0, 0.0, 1.0};
  task.body_position_goals[0].accurate = {true, true, false};
  task.penalty_check_interval = 0.5;
  const auto plan = compiledPlan(task, kOneBody);
  // Lagging 3 units behind the linear path mid-way is not checked; 9.2 of 10 is exact.
  const Valuation inside = valueTrajectory(plan, walkForward(9.2 / 5.0));
  EXPECT_EQ(inside.path_violations, 0);
  EXPECT_DOUBLE_EQ(inside.fitness, 0.0);
  EXPECT_NEAR(valueTrajectory(plan, walkForward(1.6)).fitness, (2.0 - 1.0) / 10.0, 1e-12);
}

TEST(Valuation, PathLimitAroundTheLinearPathFromStartToGoal) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].max_distance = {0.0, 0.0, 1.0};  // within 1 unit of z = 2t
  task.penalty_check_interval = 0.5;
  const auto plan = compiledPlan(task, kOneBody);
  EXPECT_EQ(valueTrajectory(plan, walkForward(2.0)).path_violations, 0);
  // z = 1.5 t lags 0.5 t behind: more than 1 unit from t > 2 on: checks 2.5 .. 5.0.
  EXPECT_EQ(valueTrajectory(plan, walkForward(1.5)).path_violations, 6);
}

TEST(Valuation, PathLimitBendsThroughIntermediateKeyPoses) {
  Task task = forwardTask(10.0);
  task.body_position_goals[0].max_distance = {0.0, 0.0, 0.5};
  task.penalty_check_interval = 0.5;
  // Stand still until 2.5 s (key-pose at z = 0), then cover the 10 units in 2.5 s.
  task.key_poses.push_back(
      keyPose(2.5, {keyTarget("ball", {0, 0, 0}, false)}));
  const auto plan = compiledPlan(task, kOneBody);
  auto stand_then_run = makeTrajectory(
      5.0, 0.1, 1, [](std::size_t, double t) { return Vec3{0.0, 1.0, t < 2.5 ? 0.0 : 4.0 * (t - 2.5)}; },
      [](std::size_t, double t) { return Vec3{0, 0, t < 2.5 ? 0.0 : 4.0}; });
  const Valuation bent = valueTrajectory(plan, stand_then_run);
  EXPECT_EQ(bent.path_violations, 0);
  EXPECT_NEAR(bent.fitness, 0.0, 1e-12);
  // The straight walk now strays from the bent path (by up to 5 units at 2.5 s).
  EXPECT_GT(valueTrajectory(plan, walkForward(2.0)).path_violations, 0);
}

TEST(Valuation, VelocityGoalErrorOverTheStandardVelocity) {
  Task task;
  task.body_velocity_goals.push_back(velocityGoal("ball"));
  const auto plan = compiledPlan(task, kOneBody);
  const Valuation v = valueTrajectory(plan, walkForward(3.0));
  EXPECT_DOUBLE_EQ(termOf(plan, v, "velocity:ball"), 3.0 / 10.0);
  EXPECT_DOUBLE_EQ(termOf(plan, v, "velocity_penalty"), 0.0);
}

TEST(Valuation, ComVelocityGoal) {
  Task task;
  task.com_velocity_controlled = true;
  task.com_velocity_goal.velocity = {0.0, 0.0, 2.0};
  const auto plan = compiledPlan(task, kOneBody);
  EXPECT_DOUBLE_EQ(valueTrajectory(plan, walkForward(2.0)).fitness, 0.0);
  EXPECT_DOUBLE_EQ(valueTrajectory(plan, walkForward(1.0)).fitness, 0.1);
}

TEST(Valuation, VelocityLimitsArePenalisedLikePathLimits) {
  Task task;
  task.penalty_check_interval = 0.5;
  task.body_velocity_goals.push_back(velocityGoal("ball", {0, 0, 0}, {0, 0, 1}));
  const auto plan = compiledPlan(task, kOneBody);
  // Start and goal at rest: any speed above 1 is a violation at every check (10 checks).
  auto sprint = makeTrajectory(
      5.0, 0.1, 1, [](std::size_t, double t) { return Vec3{0, 1, t}; },
      [](std::size_t, double t) { return Vec3{0, 0, t > 0.0 ? 3.0 : 0.0}; });
  const Valuation v = valueTrajectory(plan, sprint);
  EXPECT_EQ(v.velocity_violations, 10);
  EXPECT_DOUBLE_EQ(termOf(plan, v, "velocity_penalty"), 10.0);
  EXPECT_EQ(v.path_violations, 0);
}

TEST(Valuation, EnergyIsTheWeightedKineticEnergyIntegratedOverTime) {
  Task task;
  task.energy_minimised = true;
  task.standard_energy = 4.0;
  task.energy_weights = {{"b", 0.5}};
  const auto plan = compiledPlan(task, {"a", "b"});
  // Body a at speed 2 (KE 2 J), b at speed 4 (KE 8 J, weight 1/2): 6 J for 5 s = 30 J s.
  auto samples = makeTrajectory(
      5.0, 0.1, 2, [](std::size_t b, double t) { return Vec3{0, 1, (b + 1) * 2.0 * t}; },
      [](std::size_t b, double) { return Vec3{0, 0, (b + 1) * 2.0}; });
  const Valuation v = valueTrajectory(plan, samples);
  EXPECT_NEAR(termOf(plan, v, "energy"), 30.0 / 4.0, 1e-9);
  EXPECT_NEAR(v.fitness, 7.5, 1e-9);
}

TEST(Valuation, FitnessIsTheSumOfAllTerms) {
  Task task = limitedTask(PenaltyMode::Additive);
  task.energy_minimised = true;
  task.body_velocity_goals.push_back(velocityGoal("ball"));
  const auto plan = compiledPlan(task, kOneBody);
  const Valuation v = valueTrajectory(plan, walkAndFall(3.0));
  double sum = 0.0;
  for (double t : v.terms) sum += t;
  EXPECT_EQ(v.terms.size(), plan.term_names.size());
  EXPECT_DOUBLE_EQ(v.fitness, sum);
  EXPECT_GT(termOf(plan, v, "energy"), 0.0);
  EXPECT_GT(termOf(plan, v, "path_penalty"), 0.0);
  EXPECT_GT(termOf(plan, v, "velocity:ball"), 0.0);
  EXPECT_GT(termOf(plan, v, "position:ball"), 0.0);
}

TEST(Valuation, BlowUpGetsTheWorstFiniteFitness) {
  Task task = forwardTask(10.0);
  task.energy_minimised = true;
  const auto plan = compiledPlan(task, kOneBody);
  const Valuation flagged = valueTrajectory(plan, walkForward(2.0), /*blew_up=*/true);
  EXPECT_TRUE(flagged.blew_up);
  EXPECT_EQ(flagged.fitness, kBlowUpFitness);
  EXPECT_EQ(termOf(plan, flagged, "blow_up"), kBlowUpFitness);
  EXPECT_EQ(termOf(plan, flagged, "position:ball"), 0.0);

  auto samples = walkForward(2.0);
  samples[20].body_positions[0].y = std::numeric_limits<double>::quiet_NaN();
  ValuationRun run(plan);
  std::size_t observed = 0;
  while (observed < samples.size() && run.observe(samples[observed])) ++observed;
  EXPECT_EQ(observed, 20u);  // asks the simulation to stop
  const Valuation nan = run.finish(samples[observed], false);
  EXPECT_TRUE(nan.blew_up);
  EXPECT_EQ(nan.fitness, kBlowUpFitness);
  EXPECT_TRUE(std::isfinite(nan.fitness));

  samples = walkForward(2.0);
  samples[30].kinetic_energy[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(valueTrajectory(plan, samples).fitness, kBlowUpFitness);
}

TEST(Valuation, FinishObservesAFinalSampleNewerThanTheLastTick) {
  const auto plan = compiledPlan(forwardTask(10.0), kOneBody);
  auto samples = walkForward(2.0, 5.0, 0.5);
  ValuationRun run(plan);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) ASSERT_TRUE(run.observe(samples[i]));
  const Valuation v = run.finish(samples.back(), false);
  EXPECT_DOUBLE_EQ(v.end_time, 5.0);
  EXPECT_NEAR(v.fitness, 0.0, 1e-12);
}

}  // namespace
}  // namespace gac::fitness
