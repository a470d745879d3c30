#include "core/sim/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "core/util/vec_math.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

Model walkerModel() {
  Project project = test::walker();
  project.evolution.ga.gene_ranges.amplitude_deg = {0, 40};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {1, 11};
  project.evolution.ga.gene_ranges.phase_deg = {-90, 270};
  auto model = compile(project);
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  return std::move(model).value();
}

TEST(Controller, GenomeLayoutIsStepMajorThenJointThenParameter) {
  const Model model = walkerModel();  // 4 controlled joints, 2 time steps
  std::vector<double> genome(model.genomeLength(), 0.0);
  genome[geneIndex(1, 2, 0, 4)] = 1.0;   // amplitude of joint 2 in step 1
  genome[geneIndex(0, 3, 1, 4)] = 0.5;   // frequency of joint 3 in step 0
  genome[geneIndex(1, 0, 2, 4)] = 0.25;  // phase of joint 0 in step 1
  EXPECT_EQ(geneIndex(1, 2, 0, 4), 18u);
  const auto sinusoids = decodeGenome(model, genome).sinusoids;
  ASSERT_EQ(sinusoids.size(), 8u);
  EXPECT_NEAR(sinusoids[1 * 4 + 2].amplitude, radians(40), 1e-12);
  EXPECT_NEAR(sinusoids[0 * 4 + 3].frequency, 6.0, 1e-12);
  EXPECT_NEAR(sinusoids[1 * 4 + 0].phase, radians(0), 1e-12);
  EXPECT_NEAR(sinusoids[0].phase, radians(-90), 1e-12);
  EXPECT_NEAR(sinusoids[0].frequency, 1.0, 1e-12);
  EXPECT_EQ(sinusoids[0].amplitude, 0.0);
}

TEST(Controller, GenesOutsideTheUnitIntervalAreClampedAndWrongLengthsRejected) {
  const Model model = walkerModel();
  std::vector<double> genome(model.genomeLength(), 2.0);
  EXPECT_NEAR(decodeGenome(model, genome).sinusoids[0].amplitude, radians(40), 1e-12);
  genome.pop_back();
  EXPECT_THROW(decodeGenome(model, genome), std::invalid_argument);
}

TEST(Controller, TargetVelocityIsTheSecantOfTheSine) {
  const Sinusoid s{0.5, 3.0, 0.2};
  const double t = 1.1;
  const double dt = 1.0 / 30.0;
  EXPECT_DOUBLE_EQ(motorTargetVelocity(s, t, dt), 0.5 * (std::sin(3.0 * (t + dt) + 0.2) - std::sin(3.0 * t + 0.2)) / dt);
  // Integrating the targets over whole intervals reproduces the sine exactly.
  double angle = 0.0;
  for (int k = 0; k < 90; ++k) angle += motorTargetVelocity(s, k * dt, dt) * dt;
  EXPECT_NEAR(angle, sinusoidDisplacement(s, 90 * dt), 1e-12);
}

TEST(Controller, TimeStepLookup) {
  const Model model = walkerModel();
  EXPECT_EQ(timeStepAt(model, 0.0), 0u);
  EXPECT_EQ(timeStepAt(model, 0.999), 0u);
  EXPECT_EQ(timeStepAt(model, 1.0), 1u);
  EXPECT_EQ(timeStepAt(model, 5.0), 1u);
}

// With nothing in the way (no gravity, no ground) the joint follows
// theta(t) = a (sin(w t + p) - sin p) at every control tick, within 0.5 degrees.
TEST(Controller, UnobstructedJointFollowsTheSine) {
  Project project = test::twoBodyHinge();
  project.task.time_steps = {3.0};
  project.evolution.ga.gene_ranges.amplitude_deg = {0, 60};
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {0, 8};
  project.evolution.ga.gene_ranges.phase_deg = {0, 360};
  const auto model = compile(project);
  ASSERT_TRUE(model.ok());
  const std::vector<double> genome{0.5, 0.5, 0.25};  // 30 degrees, 4 rad/s, 90 degrees
  const Sinusoid sine = decodeGenome(model.value(), genome).sinusoids[0];
  SimState state(model.value());
  test::AngleRecorder recorder;
  const SimResult result = simulate(model.value(), genome, state, {}, &recorder);
  ASSERT_EQ(recorder.times.size(), 91u);  // t = 0 and 90 control intervals
  double worst = 0.0;
  for (std::size_t k = 0; k < recorder.times.size(); ++k)
    worst = std::max(worst, std::abs(recorder.angles[k] - sinusoidDisplacement(sine, recorder.times[k])));
  EXPECT_LT(degrees(worst), 0.5);
  EXPECT_FALSE(result.blew_up);
  EXPECT_EQ(result.steps, 720);
}

TEST(Controller, ObserverCanStopTheEvaluation) {
  struct StopAtOneSecond : SimObserver {
    bool onControlTick(const SimFrame& frame) override { return frame.time < 1.0 - 1e-9; }
  } stopper;
  const auto model = compile(test::twoBodyHinge());
  SimState state(model.value());
  const SimResult result = simulate(model.value(), std::vector<double>{0.5, 0.5, 0.5}, state, {}, &stopper);
  EXPECT_TRUE(result.stopped_early);
  EXPECT_EQ(result.steps, 240);
  EXPECT_NEAR(result.final_frame.time, 1.0, 1e-9);
}

}  // namespace
}  // namespace gac::sim
