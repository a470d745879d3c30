// Uncontrolled joints in "hold" mode keep their angle: a character with no controlled joint
// stands where it was put, instead of creeping away on its velocity-only motors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "core/util/vec_math.hpp"

namespace gac::sim {
namespace {

/// The sample with every joint uncontrolled (so every hinge holds).
Model holdingModel(const std::string& sample) {
  auto project = io::loadProject(std::filesystem::path(GAC_SOURCE_DIR) / "samples" / sample);
  EXPECT_TRUE(project.ok()) << project.diagnostics().toString();
  Project p = project.value();
  p.task.controlled_joints.clear();
  p.evolution.ga.genotype_dimension = 0;
  p.scene.uncontrolled_joints = UncontrolledJointMode::Hold;
  auto model = compile(p);
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  return std::move(model).value();
}

/// Largest horizontal distance of the COM from its start, and largest joint-angle change,
/// over 5 s of holding.
struct Drift {
  double com = 0.0;    // length units
  double angle = 0.0;  // radians
  double late_speed = 0.0;  // rad/s: the fastest joint in the last 2 s (jitter)
};

class DriftObserver : public SimObserver {
 public:
  bool onControlTick(const SimFrame& frame) override {
    if (!started_) {
      start_ = frame;
      started_ = true;
    }
    const double dx = frame.com.x - start_.com.x;
    const double dz = frame.com.z - start_.com.z;
    drift.com = std::max(drift.com, std::sqrt(dx * dx + dz * dz));
    for (std::size_t h = 0; h < frame.joint_angles.size(); ++h) {
      drift.angle = std::max(drift.angle, std::abs(frame.joint_angles[h] - start_.joint_angles[h]));
      if (frame.time >= 3.0) drift.late_speed = std::max(drift.late_speed, std::abs(frame.joint_velocities[h]));
    }
    return true;
  }
  Drift drift;

 private:
  SimFrame start_;
  bool started_ = false;
};

Drift holdFor5Seconds(const std::string& sample) {
  const Model model = holdingModel(sample);
  SimState state(model);
  DriftObserver observer;
  SimOptions options;
  options.seconds = 5.0;
  const SimResult result = simulate(model, {}, state, options, &observer);
  EXPECT_FALSE(result.blew_up) << result.blow_up_reason;
  return observer.drift;
}

// With velocity-only holding motors the 11dof's COM crept 0.90 units and a joint 13.6
// degrees in 5 s; holding the angle it is 0.006 units and 0.08 degrees.
TEST(Holding, ElevenDofStandsStill) {
  const Drift drift = holdFor5Seconds("11dof");
  EXPECT_LT(drift.com, 0.05);
  EXPECT_LT(degrees(drift.angle), 1.0);
  EXPECT_LT(drift.late_speed, 0.005) << "the holding motors jitter";
}

// Before: 0.17 units; now 0.003.
TEST(Holding, HumanoidStandsStill) {
  const Drift drift = holdFor5Seconds("15dof-humanoid");
  EXPECT_LT(drift.com, 0.05);
  EXPECT_LT(degrees(drift.angle), 1.0);
  EXPECT_LT(drift.late_speed, 0.005) << "the holding motors jitter";
}

// A holding joint keeps the angle its animation started with, also from a loaded state,
// so a continued animation holds what the uninterrupted one held.
TEST(Holding, TheHoldAngleTravelsWithTheEnvironmentState) {
  const Model model = holdingModel("11dof");
  SimState state(model);
  EnvironmentState start = state.captureState();
  for (JointState& joint : start.joints) EXPECT_EQ(joint.hold_angle, 0.0);
  start.joints[0].angle = 0.2;   // starts bent ...
  start.joints[0].hold_angle = 0.0;  // ... and holds the structure's pose: it straightens
  ASSERT_FALSE(state.setStartState(start, "s").hasErrors());
  SimOptions options;
  options.seconds = 1.0;
  simulate(model, {}, state, options);
  const EnvironmentState end = state.captureState();
  EXPECT_EQ(end.joints[0].hold_angle, 0.0);
  EXPECT_LT(std::abs(end.joints[0].angle), 0.02);
}

}  // namespace
}  // namespace gac::sim
