// JointMotor moves the chain as Bullet's btMultiBodyJointMotor does, with and without a ground
// contact, as a velocity motor and as a holding (position) motor, at the bound and below it, up
// to float rounding: its row's response is a column of our own inverse mass matrix
// (core/sim/mass_matrix.hpp), Bullet's motor takes its own pass over the tree. The measure of
// rounding is Bullet's motor against itself with the chain started a millionth more tilted.

#include "core/sim/joint_motor.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/sim/box_chain.hpp"

namespace gac::sim {
namespace {

struct MotorCase {
  bool ground = true;
  btScalar max_impulse = btScalar(0.5);
  btScalar position_gain = 0;
};

/// The box chain falling onto the ground or into the void while both hinges are driven;
/// returns its state after 240 steps.
template <class Motor>
std::vector<btScalar> run(const MotorCase& c, const test::BoxChainStart& start = {}) {
  ResponseSolver solver;
  test::BoxChain chain(solver, c.ground, start);
  std::vector<std::unique_ptr<Motor>> motors;
  for (int link = 0; link < 2; ++link) {
    std::unique_ptr<Motor> motor;
    if constexpr (std::is_same_v<Motor, JointMotor>)
      motor = std::make_unique<Motor>(solver, &chain.body, link, c.max_impulse);
    else motor = std::make_unique<Motor>(&chain.body, link, btScalar(0), c.max_impulse);
    motor->setPositionTarget(btScalar(0.2), c.position_gain);
    chain.world.addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
  }
  for (int step = 0; step < 240; ++step) {
    motors[0]->setVelocityTarget(btScalar(step % 60 < 30 ? 3 : -3));
    motors[1]->setVelocityTarget(btScalar(step % 40 < 20 ? -2 : 2));
    chain.step();
  }
  for (auto& motor : motors) chain.world.removeMultiBodyConstraint(motor.get());
  return chain.state();
}

double largestDifference(const std::vector<btScalar>& a, const std::vector<btScalar>& b) {
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(double(a[i]) - double(b[i])));
  return largest;
}

void expectSameMotion(const MotorCase& c) {
  test::BoxChainStart nudge;
  nudge.tilt *= btScalar(1 + 1e-6);
  const std::vector<btScalar> bullet = run<btMultiBodyJointMotor>(c);
  const std::vector<btScalar> nudged = run<btMultiBodyJointMotor>(c, nudge);
  const std::vector<btScalar> ours = run<JointMotor>(c);
  ASSERT_EQ(bullet.size(), ours.size());
  EXPECT_LT(largestDifference(ours, bullet), 10 * largestDifference(nudged, bullet) + 1e-4);
  EXPECT_NE(bullet[0], btScalar(0));  // the motors did move the joints
}

TEST(JointMotor, MovesAsBulletsMotorOnTheGround) { expectSameMotion({true, btScalar(0.5), 0}); }
TEST(JointMotor, MovesAsBulletsMotorInTheAir) { expectSameMotion({false, btScalar(0.5), 0}); }
TEST(JointMotor, MovesAsBulletsMotorAtItsBound) { expectSameMotion({true, btScalar(0.002), 0}); }
TEST(JointMotor, MovesAsBulletsHoldingMotor) { expectSameMotion({true, btScalar(0.5), btScalar(0.1)}); }

}  // namespace
}  // namespace gac::sim
