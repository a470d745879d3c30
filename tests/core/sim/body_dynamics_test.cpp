// Bodies' mass properties and the uncontrolled-joint modes.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "core/util/vec_math.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

Project looseBox() {
  Project project;
  project.scene.gravity = {0, 0, 0};
  project.scene.has_ground = false;
  Body box = test::box("box", {0, 3, 0}, {0.5, 0.2, 0.1}, 2.0);
  box.com_offset = {0.3, 0, 0};
  box.orientation = {90, {0, 0, 1}};
  project.structure.bodies = {box};
  return project;
}

TEST(BodyDynamics, ComOffsetIsInTheBodyFrame) {
  const Model model = compile(looseBox()).value();
  EXPECT_NEAR(model.bodies[0].com_position.x, 0.0, 1e-12);  // turned 90 degrees about z: +x -> +y
  EXPECT_NEAR(model.bodies[0].com_position.y, 3.3, 1e-12);
  SimState state(model);
  SimFrame frame;
  state.fillFrame(frame);
  EXPECT_NEAR(frame.positions[0].x, 0.0, 1e-6);
  EXPECT_NEAR(frame.positions[0].y, 3.0, 1e-6);  // the body frame, not the COM
  EXPECT_NEAR(frame.com.y, 3.3, 1e-6);
}

TEST(BodyDynamics, SpinningBodyHasTheShapesInertiaAndKeepsItsEnergy) {
  const Model model = compile(looseBox()).value();
  const double ixx = 2.0 / 3.0 * (0.2 * 0.2 + 0.1 * 0.1);
  EXPECT_NEAR(model.bodies[0].inertia.x, ixx, 1e-12);
  SimState state(model);
  EnvironmentState spin = state.captureState();
  // Spin about the body's own x axis, which the 90-degree turn points along world +y.
  spin.bodies[0].angular_velocity = {0, 3, 0};
  ASSERT_FALSE(state.setStartState(spin, "spin").hasErrors());
  SimFrame frame;
  state.fillFrame(frame);
  EXPECT_NEAR(frame.kinetic_energy[0], 0.5 * ixx * 9.0, 1e-4);
  for (int i = 0; i < 240; ++i) state.step();
  state.fillFrame(frame);
  EXPECT_NEAR(frame.total_kinetic_energy, 0.5 * ixx * 9.0, 1e-3);
  EXPECT_NEAR(frame.com.y, 3.3, 1e-4);  // spinning about its centre of mass
}

TEST(BodyDynamics, PassiveUncontrolledJointsLetTheWalkerCollapse) {
  Project project = test::walker();
  project.task.controlled_joints.clear();
  auto torsoHeight = [](const Project& p) {
    const Model model = compile(p).value();
    SimState state(model);
    EnvironmentState nudged = state.captureState();  // knees starting to bend
    for (JointState& joint : nudged.joints)
      if (joint.name.find("knee") != std::string::npos) joint.velocity = 1.0;
    EXPECT_FALSE(state.setStartState(nudged, "nudge").hasErrors());
    SimOptions options;
    options.seconds = 1.5;
    return simulate(model, {}, state, options).final_frame.positions[0].y;
  };
  const double holding = torsoHeight(project);
  project.scene.uncontrolled_joints = UncontrolledJointMode::Passive;
  const double limp = torsoHeight(project);
  EXPECT_NEAR(holding, 2.6, 0.1);
  EXPECT_LT(limp, holding - 0.5);
}

}  // namespace
}  // namespace gac::sim
