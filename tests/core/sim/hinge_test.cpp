// Hinge angle convention: the angle is body1's rotation relative to body0 about the axis,
// whichever of the two Bullet's tree makes the parent.

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/compile.hpp"
#include "core/sim/sim_state.hpp"
#include "core/util/vec_math.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

struct Outcome {
  double joint_angle;     // what SimState reports
  double relative_angle;  // measured from the bodies' orientations: right relative to left about +z
  Vec3 right_position;
  Vec3 left_position;
  double max_violation;
};

Outcome driveHinge(const Project& project, double velocity, double seconds) {
  const auto model = compile(project);
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  SimState state(model.value());
  state.setMotorVelocity(0, velocity);
  const int steps = static_cast<int>(std::lround(seconds / project.scene.physics_step));
  for (int i = 0; i < steps; ++i) state.step();
  SimFrame frame;
  state.fillFrame(frame);
  const int left = *model->findBody("left");
  const int right = *model->findBody("right");
  const Quat relative = conjugate(frame.orientations[left]) * frame.orientations[right];
  return {state.jointAngle(0), 2.0 * std::atan2(relative.z, relative.w), frame.positions[right], frame.positions[left],
          state.maxJointLimitViolation()};
}

TEST(Hinge, PositiveVelocityTurnsBody1PositivelyAboutTheAxisWithEitherRoot) {
  // Equal masses: the root is the first body listed, so listing order picks the root side.
  for (bool left_first : {true, false}) {
    SCOPED_TRACE(left_first ? "root = left (body0)" : "root = right (body1)");
    const Project project = test::twoBodyHinge(left_first);
    const auto model = compile(project);
    ASSERT_TRUE(model.ok());
    EXPECT_EQ(model->bodies[model->groups[0].root_body].name, left_first ? "left" : "right");
    const Outcome outcome = driveHinge(project, 1.0, 0.5);
    EXPECT_NEAR(outcome.joint_angle, 0.5, 0.02);
    EXPECT_NEAR(outcome.relative_angle, outcome.joint_angle, 1e-4);
  }
}

TEST(Hinge, RootSideDoesNotChangeTheMotion) {
  const Outcome a = driveHinge(test::twoBodyHinge(true), 1.0, 1.0);
  const Outcome b = driveHinge(test::twoBodyHinge(false), 1.0, 1.0);
  EXPECT_NEAR(a.joint_angle, b.joint_angle, 1e-3);
  EXPECT_NEAR(a.relative_angle, b.relative_angle, 1e-3);
  EXPECT_NEAR(a.right_position.x, b.right_position.x, 5e-3);
  EXPECT_NEAR(a.left_position.x, b.left_position.x, 5e-3);
  EXPECT_NEAR(a.right_position.y, b.right_position.y, 5e-3);
  // Equal bodies folding about the pivot: both centres move in towards it.
  EXPECT_NEAR(a.right_position.x, std::cos(0.5), 5e-3);
  EXPECT_NEAR(a.left_position.x, -std::cos(0.5), 5e-3);
}

TEST(Hinge, ReversedAxisReversesTheAngle) {
  Project project = test::twoBodyHinge();
  project.structure.hinges[0].axis = {0, 0, -1};
  const Outcome outcome = driveHinge(project, 1.0, 0.5);
  EXPECT_NEAR(outcome.joint_angle, 0.5, 0.02);
  EXPECT_NEAR(outcome.relative_angle, -outcome.joint_angle, 1e-4);  // measured about +z
}

TEST(Hinge, LimitsStopTheJointOnBothSidesWhicheverTheRoot) {
  for (bool left_first : {true, false}) {
    for (double velocity : {2.0, -2.0}) {
      SCOPED_TRACE(std::string(left_first ? "root left" : "root right") + (velocity > 0 ? ", upwards" : ", downwards"));
      Project project = test::twoBodyHinge(left_first);
      project.structure.hinges[0].limit_low_deg = -20;
      project.structure.hinges[0].limit_high_deg = 30;
      const Outcome outcome = driveHinge(project, velocity, 2.0);
      EXPECT_NEAR(degrees(outcome.joint_angle), velocity > 0 ? 30.0 : -20.0, 1.5);
      EXPECT_NEAR(degrees(outcome.relative_angle), degrees(outcome.joint_angle), 0.01);
      EXPECT_LT(degrees(outcome.max_violation), 1.5);
    }
  }
}

TEST(Hinge, DebugRagdollSwitchesMotorsOffAndBackOn) {
  const auto model = compile(test::twoBodyHinge());
  ASSERT_TRUE(model.ok());
  SimState state(model.value());
  auto stepFor = [&](double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / model.value().scene.physics_step)); ++i) state.step();
  };
  state.setMotorVelocity(0, 1.0);
  stepFor(0.25);
  EXPECT_EQ(state.stepCount(), 60);
  EXPECT_NEAR(state.jointVelocity(0), 1.0, 1e-3);
  state.setRagdoll(true);
  EXPECT_TRUE(state.ragdoll());
  state.setMotorTarget(0, -1.0);  // ignored: no motor
  stepFor(0.25);
  EXPECT_GT(state.jointVelocity(0), 0.5);  // no gravity, no motor: it keeps turning the same way
  state.setRagdoll(false);  // motors back on, holding still
  stepFor(0.1);
  EXPECT_NEAR(state.jointVelocity(0), 0.0, 1e-3);
  state.reset();
  EXPECT_EQ(state.jointAngle(0), 0.0);
  EXPECT_EQ(state.stepCount(), 0);
}

}  // namespace
}  // namespace gac::sim
