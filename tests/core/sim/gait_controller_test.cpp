// The gait controller: its genome layout, mirrored joints, the balance signals, and a joint
// that follows its pattern in closed loop.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/model/genome_layout.hpp"
#include "core/sim/compile.hpp"
#include "core/sim/controller.hpp"
#include "core/sim/simulate.hpp"
#include "core/util/vec_math.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

// The test walker (left/right hip and knee, two time steps) with a gait controller.
Project gaitWalker(bool balance) {
  Project project = test::walker();
  project.task.controller.kind = ControllerKind::Gait;
  project.task.controller.mirrored = {{"left_hip", "right_hip"}, {"left_knee", "right_knee"}};
  if (balance) project.task.controller.balance.body = "torso";
  project.task.controller.balance.signals = {BalanceSignal::Pitch, BalanceSignal::Roll};
  return project;
}

TEST(GaitController, LayoutHasOneFrequencyPerStepAndGenesOnlyForTheLeftOfEachPair) {
  const GenomeLayout layout = genomeLayout(gaitWalker(true).task);
  // Per step: frequency + 2 drivers x (amplitude, offset, phase); then 2 drivers x 2 gains.
  EXPECT_EQ(layout.length, 2u * (1 + 2 * 3) + 2 * 2);
  EXPECT_EQ(gaitWalker(true).task.genomeLength(), layout.length);
  EXPECT_EQ(genomeLayout(gaitWalker(false).task).length, 14u);
  EXPECT_EQ(layout.drivers, 2u);
  // Controlled joints: left_hip, left_knee, right_hip, right_knee.
  EXPECT_EQ(layout.amplitude(1, 2), layout.amplitude(1, 0));  // right hip = left hip's genes
  EXPECT_TRUE(layout.mirrored[2]);
  EXPECT_FALSE(layout.mirrored[0]);
  EXPECT_EQ(layout.frequency(0, 1), 0u);
  EXPECT_EQ(layout.frequency(1, 3), 7u);
  EXPECT_EQ(layout.offset(0, 1), 5u);
  EXPECT_EQ(layout.gain(3, 1), 14u + 1 * 2 + 1);
  // Every gene has one meaning, and the meanings name the left joints.
  const auto gain = layout.meaning(layout.gain(3, 1));
  EXPECT_EQ(gain.role, GeneRole::Gain);
  EXPECT_EQ(gain.joint, 1u);
  EXPECT_EQ(gain.signal, 1u);
  EXPECT_TRUE(layout.meaning(7).shared);
  EXPECT_EQ(layout.meaning(layout.phase(1, 3)).role, GeneRole::Phase);
  EXPECT_EQ(layout.meaning(layout.phase(1, 3)).step, 1u);
}

TEST(GaitController, TheThesisLayoutIsUnchanged) {
  const Project project = test::walker();
  const GenomeLayout layout = genomeLayout(project.task);
  EXPECT_EQ(layout.length, 4u * 3 * 2);
  for (std::size_t step = 0; step < 2; ++step)
    for (std::size_t joint = 0; joint < 4; ++joint) {
      EXPECT_EQ(layout.amplitude(step, joint), geneIndex(step, joint, 0, 4));
      EXPECT_EQ(layout.frequency(step, joint), geneIndex(step, joint, 1, 4));
      EXPECT_EQ(layout.phase(step, joint), geneIndex(step, joint, 2, 4));
    }
}

TEST(GaitController, MirroredJointsRunHalfACycleLaterAndMirrorRollGains) {
  Project project = gaitWalker(true);
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {2.0, 6.0};
  const auto model = compile(project);
  ASSERT_TRUE(model.ok()) << model.diagnostics().toString();
  std::vector<double> genome(model->genomeLength(), 0.25);
  genome[0] = 0.5;  // step 0 frequency
  const JointPatterns patterns = decodeGenome(model.value(), genome);
  const Sinusoid& left = patterns.sinusoids[0];
  const Sinusoid& right = patterns.sinusoids[2];
  EXPECT_DOUBLE_EQ(left.frequency, 4.0);
  EXPECT_DOUBLE_EQ(right.frequency, 4.0);
  EXPECT_DOUBLE_EQ(right.amplitude, left.amplitude);
  EXPECT_DOUBLE_EQ(right.offset, left.offset);
  EXPECT_NEAR(right.phase - left.phase, std::numbers::pi, 1e-12);
  // The hip's offset spans its limits, -60..60 degrees: gene 0.25 is -30.
  EXPECT_NEAR(degrees(left.offset), -30.0, 1e-9);
  // Past the ramp, the right's pattern at t is the left's half a period later.
  const double half_period = std::numbers::pi / 4.0;
  EXPECT_NEAR(gaitPatternAngle(right, 1.3, 0.5), gaitPatternAngle(left, 1.3 + half_period, 0.5), 1e-12);
  // Gains: the pitch gain is shared, the roll gain negated on the right.
  ASSERT_EQ(patterns.gains.size(), 4u * 2);
  EXPECT_DOUBLE_EQ(patterns.gains[2 * 2 + 0], patterns.gains[0 * 2 + 0]);
  EXPECT_DOUBLE_EQ(patterns.gains[2 * 2 + 1], -patterns.gains[0 * 2 + 1]);
  EXPECT_DOUBLE_EQ(patterns.gains[0], -1.0);  // gene 0.25 of [-2, 2]
}

TEST(GaitController, RampStartsFromTheStartPose) {
  const Sinusoid s{0.4, 3.0, 1.0, 0.2};
  EXPECT_DOUBLE_EQ(gaitPatternAngle(s, 0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(gaitPatternAngle(s, 0.7, 0.5), 0.2 + 0.4 * std::sin(3.0 * 0.7 + 1.0));
  EXPECT_DOUBLE_EQ(gaitPatternAngle(s, 0.7, 0.0), 0.2 + 0.4 * std::sin(3.0 * 0.7 + 1.0));
  EXPECT_LT(std::abs(gaitPatternAngle(s, 0.05, 0.5)), 0.02);
}

TEST(GaitController, BalanceSignalsReadPitchRollTheirRatesAndTheSpeedError) {
  const Model model = test::compiled(gaitWalker(true));
  SimFrame frame;
  frame.resize(model);
  frame.orientations[0] = quatFromAxisAngle({1, 0, 0}, 0.3);
  frame.orientations[1] = quatFromAxisAngle({0, 0, -1}, 0.2);
  frame.angular_velocities[0] = {0.5, 0.0, 0.0};
  frame.angular_velocities[1] = {0.0, 0.0, -0.7};
  frame.com_velocity = {0.0, 0.0, 2.5};
  const auto pitched = balanceSignals(model, frame, 0, 2.0);
  EXPECT_NEAR(pitched[0], 0.3, 1e-12);  // leaning forward, toward +Z
  EXPECT_NEAR(pitched[1], 0.5, 1e-12);
  EXPECT_NEAR(pitched[2], 0.5, 1e-12);
  EXPECT_NEAR(pitched[3], 0.0, 1e-12);
  const auto rolled = balanceSignals(model, frame, 1, 2.0);
  EXPECT_NEAR(rolled[3], 0.2, 1e-12);  // leaning to its left, toward +X
  EXPECT_NEAR(rolled[4], 0.7, 1e-12);
  EXPECT_NEAR(rolled[0], 0.0, 1e-12);
}

TEST(GaitController, ComOffsetIsHowFarTheComIsAheadOfTheFeetOnTheGround) {
  const Model model = test::compiled(gaitWalker(true));
  SimFrame frame;
  frame.resize(model);
  frame.orientations.assign(model.bodies.size(), Quat{});
  const int left = *model.findBody("left_foot");
  const int right = *model.findBody("right_foot");
  frame.positions[static_cast<std::size_t>(left)] = {0.0, 0.0, 1.0};
  frame.positions[static_cast<std::size_t>(right)] = {0.0, 0.0, 3.0};
  frame.com = {0.0, 2.0, 2.5};
  EXPECT_DOUBLE_EQ(balanceSignals(model, frame, 0, 0.0)[5], 0.0);  // no foot down: nothing to be ahead of
  frame.ground_contact[static_cast<std::size_t>(left)] = 1;
  EXPECT_DOUBLE_EQ(balanceSignals(model, frame, 0, 0.0)[5], 1.5);
  frame.ground_contact[static_cast<std::size_t>(right)] = 1;
  EXPECT_DOUBLE_EQ(balanceSignals(model, frame, 0, 0.0)[5], 0.5);  // ahead of their midpoint
}

TEST(GaitController, DistanceErrorIsHowFarTheComIsAheadOfItsSchedule) {
  const Model model = test::compiled(gaitWalker(true));
  SimFrame frame;
  frame.resize(model);
  frame.orientations.assign(model.bodies.size(), Quat{});
  frame.time = 2.0;
  frame.com = model.initial_com + Vec3{0.0, 0.0, 2.5};
  const auto index = static_cast<std::size_t>(BalanceSignal::DistanceError);
  EXPECT_NEAR(balanceSignals(model, frame, 0, 1.5)[index], -0.5, 1e-12);  // 2 s at 1.5 units/s: 3 units
  EXPECT_NEAR(balanceSignals(model, frame, 0, 1.0)[index], 0.5, 1e-12);
}

TEST(GaitController, HeightErrorIsHowFarTheBodyIsAboveItsStartHeight) {
  const Model model = test::compiled(gaitWalker(true));
  SimFrame frame;
  frame.resize(model);
  frame.orientations.assign(model.bodies.size(), Quat{});
  const auto index = static_cast<std::size_t>(BalanceSignal::HeightError);
  frame.positions[0] = model.bodies[0].position + Vec3{0.3, -0.25, 4.0};  // sunk by 0.25, moved on
  EXPECT_NEAR(balanceSignals(model, frame, 0, 2.0)[index], -0.25, 1e-12);
  frame.positions[1] = model.bodies[1].position + Vec3{0.0, 0.1, 0.0};
  EXPECT_NEAR(balanceSignals(model, frame, 1, 2.0)[index], 0.1, 1e-12);  // the body asked for
}

TEST(GaitController, HeadingAndLateralErrorSayHowFarTheBodyTurnedAndDriftedToTheSide) {
  const Model model = test::compiled(gaitWalker(true));
  SimFrame frame;
  frame.resize(model);
  frame.orientations.assign(model.bodies.size(), Quat{});
  frame.orientations[0] = quatFromAxisAngle({0, 1, 0}, 0.4);  // turned about +Y: +Z toward +X
  frame.com = model.initial_com + Vec3{-0.3, 0.0, 5.0};
  const auto signals = balanceSignals(model, frame, 0, 1.0);
  EXPECT_NEAR(signals[static_cast<std::size_t>(BalanceSignal::Heading)], 0.4, 1e-12);
  EXPECT_NEAR(signals[static_cast<std::size_t>(BalanceSignal::LateralError)], -0.3, 1e-12);
  EXPECT_NEAR(signals[static_cast<std::size_t>(BalanceSignal::Roll)], 0.0, 1e-12);  // a turn is no lean
  // Pitched forward as well, the heading still reads the turn alone.
  frame.orientations[0] = quatFromAxisAngle({0, 1, 0}, 0.4) * quatFromAxisAngle({1, 0, 0}, 0.3);
  EXPECT_NEAR(balanceSignals(model, frame, 0, 1.0)[static_cast<std::size_t>(BalanceSignal::Heading)], 0.4, 1e-12);
}

TEST(GaitController, MirroredJointsAnswerTheSidewaysSignalsTheOtherWay) {
  Project project = gaitWalker(true);
  project.task.controller.balance.signals = {BalanceSignal::DistanceError, BalanceSignal::Heading,
                                             BalanceSignal::LateralError};
  const Model model = test::compiled(project);
  std::vector<double> genome(model.genomeLength(), 0.8);
  const JointPatterns patterns = decodeGenome(model, genome);
  ASSERT_EQ(patterns.gains.size(), 4u * 3);
  // Joint 2 is the right hip, joint 0 the left.
  EXPECT_DOUBLE_EQ(patterns.gains[2 * 3 + 0], patterns.gains[0 * 3 + 0]);
  EXPECT_DOUBLE_EQ(patterns.gains[2 * 3 + 1], -patterns.gains[0 * 3 + 1]);
  EXPECT_DOUBLE_EQ(patterns.gains[2 * 3 + 2], -patterns.gains[0 * 3 + 2]);
  EXPECT_GT(patterns.gains[0 * 3 + 1], 0.0);
}

TEST(GaitController, EveryLegJointKnowsTheOneFootBelowIt) {
  Project project = gaitWalker(true);
  const Model model = test::compiled(project);
  const std::vector<std::string> expected{"left_foot", "left_foot", "right_foot", "right_foot"};
  ASSERT_EQ(model.leg_foot.size(), project.task.controlled_joints.size());
  for (std::size_t j = 0; j < expected.size(); ++j) {
    SCOPED_TRACE(project.task.controlled_joints[j]);
    ASSERT_GE(model.leg_foot[j], 0);
    EXPECT_EQ(model.bodies[static_cast<std::size_t>(model.leg_foot[j])].name, expected[j]);
  }
  project.task.foot_bodies.clear();
  for (int foot : test::compiled(project).leg_foot) EXPECT_EQ(foot, -1);
}

// SIMBICON's split: the stance leg keeps the torso up, the swing leg places the foot. How
// much a leg stands fades out as its foot rises by its own height (test walker: 0.1).
TEST(GaitController, ByLegFeedsTheLeanToAStanceLegAndTheComToASwingLeg) {
  Project project = gaitWalker(true);
  project.task.controller.balance.by_leg = true;
  const Model model = test::compiled(project);
  SimFrame frame;
  frame.resize(model);
  const std::size_t left_hip = 0;
  const auto foot = static_cast<std::size_t>(model.leg_foot[left_hip]);
  frame.positions[foot] = model.bodies[foot].position;  // standing where it started
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::Pitch, frame), 1.0);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::RollRate, frame), 1.0);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::HeightError, frame), 1.0);  // a stance job
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::SpeedError, frame), 0.0);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::ComOffset, frame), 0.0);
  frame.positions[foot].y += 0.05;  // half-way up
  EXPECT_NEAR(balanceSignalWeight(model, left_hip, BalanceSignal::Pitch, frame), 0.5, 1e-9);
  EXPECT_NEAR(balanceSignalWeight(model, left_hip, BalanceSignal::DistanceError, frame), 0.5, 1e-9);
  frame.positions[foot].y += 1.0;  // swinging
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::Pitch, frame), 0.0);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(model, left_hip, BalanceSignal::ComOffset, frame), 1.0);

  project.task.controller.balance.by_leg = false;
  const Model unsplit = test::compiled(project);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(unsplit, left_hip, BalanceSignal::Pitch, frame), 1.0);
  EXPECT_DOUBLE_EQ(balanceSignalWeight(unsplit, left_hip, BalanceSignal::SpeedError, frame), 1.0);
}

TEST(GaitController, ByLegChangesTheMotionOfAWalkerWithFeedback) {
  Project project = gaitWalker(true);
  project.task.controller.balance.signals = {BalanceSignal::Pitch, BalanceSignal::SpeedError, BalanceSignal::ComOffset};
  const Model unsplit = test::compiled(project);
  project.task.controller.balance.by_leg = true;
  const Model split = test::compiled(project);
  const std::vector<double> genome(unsplit.genomeLength(), 0.8);
  SimState a(unsplit), b(split);
  const SimResult ra = simulate(unsplit, genome, a, {});
  const SimResult rb = simulate(split, genome, b, {});
  EXPECT_GT(length(ra.final_frame.positions[0] - rb.final_frame.positions[0]), 1e-3);
}

// With nothing in the way the joint keeps to its pattern, offset included, within 1 degree.
TEST(GaitController, UnobstructedJointFollowsItsPattern) {
  Project project = test::twoBodyHinge();
  project.task.time_steps = {3.0};
  project.task.controller.kind = ControllerKind::Gait;
  project.structure.hinges[0].limit_low_deg = -90;
  project.structure.hinges[0].limit_high_deg = 90;
  project.evolution.ga.gene_ranges.amplitude_deg = {0, 60};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {0, 8};
  const auto model = compile(project);
  ASSERT_TRUE(model.ok()) << model.diagnostics().toString();
  const std::vector<double> genome{0.5, 0.5, 0.6, 0.25};  // 4 rad/s; 30 deg, offset 18 deg, phase 90 deg
  const Sinusoid sine = decodeGenome(model.value(), genome).sinusoids[0];
  EXPECT_NEAR(degrees(sine.offset), 18.0, 1e-9);
  SimState state(model.value());
  test::AngleRecorder recorder;
  simulate(model.value(), genome, state, {}, &recorder);
  double worst = 0.0;
  for (std::size_t k = 0; k < recorder.times.size(); ++k)
    worst = std::max(worst, std::abs(recorder.angles[k] - gaitPatternAngle(sine, recorder.times[k], 0.5)));
  EXPECT_LT(degrees(worst), 1.0);
}

// A pattern that asks for more than the joint's range is clipped at its limits, so the motor
// never drives the joint into its stop (which soft limits give way to).
TEST(GaitController, ThePatternIsClippedAtTheJointLimits) {
  Project project = test::twoBodyHinge();
  project.task.time_steps = {3.0};
  project.task.controller.kind = ControllerKind::Gait;
  project.structure.hinges[0].limit_low_deg = -10;
  project.structure.hinges[0].limit_high_deg = 10;
  project.structure.hinges[0].max_force = 400;
  project.evolution.ga.gene_ranges.amplitude_deg = {0, 60};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {0, 8};
  const auto model = compile(project);
  ASSERT_TRUE(model.ok()) << model.diagnostics().toString();
  const std::vector<double> genome{0.5, 1.0, 0.5, 0.25};  // 60 degrees about the middle of a 20-degree range
  SimState state(model.value());
  const SimResult result = simulate(model.value(), genome, state);
  EXPECT_LT(result.max_joint_limit_violation_deg, 0.01) << result.max_joint_limit_violation_deg;
}

TEST(GaitController, CompileRejectsBadSettings) {
  Project project = gaitWalker(true);
  project.task.controller.mirrored.push_back({"left_hip", "nothing"});
  project.task.controller.balance.body = "ghost";
  project.task.controller.tracking_gain = -1.0;
  const auto model = compile(project);
  ASSERT_FALSE(model.ok());
  const std::string errors = model.diagnostics().toString();
  EXPECT_NE(
      errors.find(
          "/task/controller/mirrored/2/right: mirrored joint \"nothing\" names no revolute joint of the structure"),
      std::string::npos)
      << errors;
  EXPECT_NE(errors.find("/task/controller/balance/body: balance body \"ghost\" is not a moving body"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/task/controller/tracking_gain"), std::string::npos) << errors;
}

}  // namespace
}  // namespace gac::sim
