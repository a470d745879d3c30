// JointLimit stops a fast joint at its limit: Bullet's limit (a row only once past the stop)
// let a joint at 20 rad/s through by about its travel in one step, 4.8 degrees at 1/240 s.

#include "core/sim/joint_limit.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/sim/compile.hpp"
#include "core/util/vec_math.hpp"
#include "core/sim/sim_state.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

/// The worst excursion (degrees) past a +-10 degree limit of a hinge driven back and forth at
/// `speed` rad/s by a motor strong enough to hold that speed.
double worstViolation(double speed) {
  Project project = test::twoBodyHinge();
  project.structure.hinges[0].limit_low_deg = -10.0;
  project.structure.hinges[0].limit_high_deg = 10.0;
  project.structure.hinges[0].max_force = 5000.0;
  auto compiled = compile(project);
  EXPECT_TRUE(compiled.ok()) << compiled.diagnostics().toString();
  const Model model = std::move(compiled).value();
  SimState state(model);
  for (int swing = 0; swing < 6; ++swing) {
    state.setMotorVelocity(0, swing % 2 == 0 ? speed : -speed);
    for (int step = 0; step < 60; ++step) state.step();
  }
  return degrees(state.maxJointLimitViolation());
}

TEST(JointLimit, AFastJointStopsAtItsLimit) {
  EXPECT_LT(worstViolation(20.0), 0.5);
  EXPECT_LT(worstViolation(5.0), 0.5);
}

TEST(JointLimit, TheJointReachesBothStops) {
  Project project = test::twoBodyHinge();
  project.structure.hinges[0].limit_low_deg = -10.0;
  project.structure.hinges[0].limit_high_deg = 10.0;
  project.structure.hinges[0].max_force = 5000.0;
  const Model model = std::move(compile(project)).value();
  SimState state(model);
  state.setMotorVelocity(0, 20.0);
  for (int step = 0; step < 60; ++step) state.step();
  EXPECT_NEAR(degrees(state.jointAngle(0)), 10.0, 0.5);
  state.setMotorVelocity(0, -20.0);
  for (int step = 0; step < 60; ++step) state.step();
  EXPECT_NEAR(degrees(state.jointAngle(0)), -10.0, 0.5);
}

}  // namespace
}  // namespace gac::sim
