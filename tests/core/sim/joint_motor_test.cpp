// JointMotor gives the very bits of Bullet's btMultiBodyJointMotor, with and without a ground
// contact, as a velocity motor and as a holding (position) motor, at the bound and below it:
// its row's response, a column of the ResponseSolver's inverse mass matrix, is Bullet's pass.

#include "core/sim/joint_motor.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <cstring>
#include <type_traits>
#include <memory>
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
std::vector<btScalar> run(const MotorCase& c) {
  ResponseSolver solver;
  test::BoxChain chain(solver, c.ground);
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

void expectSameBits(const MotorCase& c) {
  const std::vector<btScalar> bullet = run<btMultiBodyJointMotor>(c);
  const std::vector<btScalar> ours = run<JointMotor>(c);
  ASSERT_EQ(bullet.size(), ours.size());
  EXPECT_EQ(std::memcmp(bullet.data(), ours.data(), bullet.size() * sizeof(btScalar)), 0);
  EXPECT_NE(bullet[0], btScalar(0));  // the motors did move the joints
}

TEST(JointMotor, SameBitsAsBulletsMotorOnTheGround) { expectSameBits({true, btScalar(0.5), 0}); }
TEST(JointMotor, SameBitsAsBulletsMotorInTheAir) { expectSameBits({false, btScalar(0.5), 0}); }
TEST(JointMotor, SameBitsAsBulletsMotorAtItsBound) { expectSameBits({true, btScalar(0.002), 0}); }
TEST(JointMotor, SameBitsAsBulletsHoldingMotor) { expectSameBits({true, btScalar(0.5), btScalar(0.1)}); }

}  // namespace
}  // namespace gac::sim
