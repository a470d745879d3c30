#include "core/fitness/valuation_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/fitness/valuation_test_helpers.hpp"

namespace gac::fitness {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::keyPose;
using testing::keyTarget;
using testing::positionGoal;
using testing::velocityGoal;

const std::vector<std::string> kBodies = {"pelvis", "foot"};

TEST(ValuationPlan, NamesEveryTermInOrder) {
  Task task;
  task.com_position_controlled = true;
  task.body_position_goals.push_back(positionGoal("foot", {}));
  task.key_poses.push_back(keyPose(2.5, {keyTarget("pelvis", {}, true)}));
  task.key_poses.push_back(keyPose(5.0, {keyTarget("foot", {}, true)}));
  task.body_velocity_goals.push_back(velocityGoal("pelvis"));
  task.energy_minimised = true;
  auto plan = ValuationPlan::compile(task, kBodies);
  ASSERT_TRUE(plan.ok()) << plan.diagnostics().toString();
  EXPECT_THAT(plan->term_names,
              ElementsAre("position:com", "position:foot", "keypose[0]@2.5:pelvis", "keypose[1]@5:foot",
                          "velocity:pelvis", "path_penalty", "velocity_penalty", "energy", "blow_up"));
  EXPECT_FALSE(plan->targets[2].is_final);
  EXPECT_TRUE(plan->targets[3].is_final);  // a key-pose at the end is part of the final pose
}

TEST(ValuationPlan, ReportsUnknownBodiesWithTheirSource) {
  Task task;
  task.body_position_goals.push_back(positionGoal("hand", {}));
  task.body_position_goals.back().source = SourceRef{"Phenotype.xml", 12, "Bodies_controlled_in_position"};
  auto plan = ValuationPlan::compile(task, kBodies);
  ASSERT_FALSE(plan.ok());
  EXPECT_THAT(plan.diagnostics().toString(), HasSubstr("Phenotype.xml:12"));
  EXPECT_THAT(plan.diagnostics().toString(), HasSubstr("unknown body 'hand'"));
}

TEST(ValuationPlan, NotAccurateAxesWidenTheToleranceAndAreNeverChecked) {
  Task task;
  PositionGoal goal = positionGoal("foot", {0, 0, 10});
  goal.max_distance = {0.5, 2.0, 0.0};
  goal.accurate = {false, true, true};
  goal.tolerance = {0.1, 0.0, 0.3};
  task.body_position_goals.push_back(goal);
  auto plan = ValuationPlan::compile(task, kBodies);
  ASSERT_TRUE(plan.ok());
  EXPECT_DOUBLE_EQ(plan->targets[0].tolerance.x, 0.5);
  EXPECT_DOUBLE_EQ(plan->targets[0].tolerance.z, 0.3);
  ASSERT_EQ(plan->path_limits.size(), 1u);
  EXPECT_EQ(plan->path_limits[0].during_motion, (AxisFlags{false, true, false}));
}

}  // namespace
}  // namespace gac::fitness
