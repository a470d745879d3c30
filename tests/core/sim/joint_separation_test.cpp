// Joint separation: zero for a multibody's hinges after a fall, and the gap when a body moves off.

#include "core/sim/joint_separation.hpp"

#include <gtest/gtest.h>

#include "core/sim/compile.hpp"
#include "core/sim/random_genome.hpp"
#include "core/sim/simulate.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

Model walkerModel() {
  auto compiled = compile(test::walker());
  EXPECT_TRUE(compiled.ok()) << compiled.diagnostics().toString();
  return std::move(compiled).value();
}

TEST(JointSeparation, MultibodyHingesHoldThroughARandomAnimation) {
  const Model model = walkerModel();
  SimState state(model);
  const SimResult result = simulate(model, randomGenome(model.genomeLength(), 3), state);
  ASSERT_FALSE(result.blew_up);
  EXPECT_LT(maxJointSeparation(model, result.final_frame), 1e-4);
}

TEST(JointSeparation, ABodyMovedOffItsJointIsMeasured) {
  const Model model = walkerModel();
  SimState state(model);
  SimFrame frame;
  frame.resize(model);
  state.fillFrame(frame);
  EXPECT_LT(maxJointSeparation(model, frame), 1e-6);
  frame.positions[1].y += 0.25;  // the left thigh, joined to the torso and the shin
  EXPECT_NEAR(maxJointSeparation(model, frame), 0.25, 1e-6);
}

}  // namespace
}  // namespace gac::sim
