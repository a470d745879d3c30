// Saving the state at the last frame and starting from it again.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

using ::testing::HasSubstr;

using test::compiled;

/// The state without its time (two runs that end in the same state at different clocks).
EnvironmentState timeless(EnvironmentState state) {
  state.time = 0.0;
  return state;
}

TEST(EnvironmentState, LoadingRestoresTheSavedStateExactly) {
  const Model model = compiled(test::walker());
  SimState state(model);
  simulate(model, std::vector<double>(model.genomeLength(), 0.7), state);
  const EnvironmentState saved = state.captureState();
  EXPECT_NEAR(saved.time, 2.0, 1e-12);
  EXPECT_EQ(saved.bodies.size(), 7u);
  EXPECT_EQ(saved.joints.size(), 4u);

  SimState loaded(model);
  ASSERT_FALSE(loaded.setStartState(saved, "state.json").hasErrors());
  EXPECT_EQ(timeless(loaded.captureState()), timeless(saved));
  loaded.reset();
  EXPECT_EQ(timeless(loaded.captureState()), timeless(saved));
  // And evaluations from it repeat bit for bit.
  const std::vector<double> genome(model.genomeLength(), 0.3);
  simulate(model, genome, loaded);
  const auto first = loaded.stateHash();
  SimState other(model);
  other.setStartState(saved, "state.json");
  simulate(model, genome, other);
  EXPECT_EQ(other.stateHash(), first);
}

// Without contacts the loaded state carries everything the next step depends on, so
// stopping, saving, loading and going on equals never stopping, bit for bit.
TEST(EnvironmentState, ContinuingFromASavedStateEqualsNotStopping) {
  Project project = test::walker();
  project.scene.has_ground = false;
  project.scene.uncontrolled_joints = UncontrolledJointMode::Passive;
  project.task.controlled_joints.clear();
  const Model model = compiled(project);
  // A tumbling start: every joint and the torso spinning.
  SimState state(model);
  EnvironmentState start = state.captureState();
  for (JointState& joint : start.joints) joint.velocity = 2.0;
  start.bodies[0].angular_velocity = {0.5, 1.0, 0.0};
  ASSERT_FALSE(state.setStartState(start, "start").hasErrors());

  SimOptions two_seconds;
  two_seconds.seconds = 2.0;
  simulate(model, {}, state, two_seconds);
  const EnvironmentState uninterrupted = state.captureState();

  SimOptions one_second;
  one_second.seconds = 1.0;
  simulate(model, {}, state, one_second);
  const EnvironmentState halfway = state.captureState();
  SimState continued(model);
  ASSERT_FALSE(continued.setStartState(halfway, "halfway").hasErrors());
  simulate(model, {}, continued, one_second);
  EXPECT_EQ(timeless(continued.captureState()), timeless(uninterrupted));
  EXPECT_NE(timeless(halfway), timeless(uninterrupted));
}

TEST(EnvironmentState, StatesOfAnotherStructureAreRejectedWithTheirPlace) {
  const Model model = compiled(test::walker());
  SimState state(model);
  EnvironmentState bad = state.captureState();
  bad.bodies[1].name = "ghost";
  bad.joints.pop_back();
  bad.bodies[2].linear_velocity[1] = std::nan("");
  const Diagnostics problems = state.setStartState(bad, "old.state.json");
  const std::string text = problems.toString();
  EXPECT_THAT(text, HasSubstr("old.state.json:0: /bodies/1: body \"ghost\" is not a body of this structure"));
  EXPECT_THAT(text, HasSubstr("body \"" + model.bodies[1].name + "\" of the structure is missing"));
  EXPECT_THAT(text, HasSubstr("joint \"right_knee\" of the structure is missing"));
  EXPECT_THAT(text, HasSubstr("/bodies/2: body \"" + bad.bodies[2].name + "\" has a non-finite number"));
  EXPECT_FALSE(state.hasStartState());
}

TEST(EnvironmentState, ContactsBetweenBodiesThatCannotTouchAreRejected) {
  const Model model = compiled(test::walker());
  SimState state(model);
  simulate(model, std::vector<double>(model.genomeLength(), 0.7), state);
  EnvironmentState bad = state.captureState();
  ASSERT_FALSE(bad.contacts.empty());
  const ContactState real = bad.contacts[0];
  ContactState ghost = real;
  ghost.body_a = "ghost";
  ContactState ground_only = real;
  ground_only.body_a = "";
  ground_only.body_b = "";
  ContactState too_many = real;
  too_many.points.assign(5, real.points[0]);
  too_many.points[2].applied_impulse = std::nan("");
  bad.contacts = {real, ghost, ground_only, real, too_many};
  const std::string text = state.setStartState(bad, "s.json").toString();
  EXPECT_THAT(text, HasSubstr("s.json:0: /contacts/1: body \"ghost\" is not a body of this structure"));
  EXPECT_THAT(text, HasSubstr("/contacts/2: a contact between \"(ground)\" and \"(ground)\", which never collide"));
  EXPECT_THAT(text, HasSubstr("/contacts/3: the contact between"));
  EXPECT_THAT(text, HasSubstr("appears twice"));
  EXPECT_THAT(text, HasSubstr("/contacts/4: a contact has 1 to 4 points, this one 5"));
  EXPECT_THAT(text, HasSubstr("/contacts/4/points/2: has a non-finite number"));
  EXPECT_FALSE(state.hasStartState());
}

}  // namespace
}  // namespace gac::sim
