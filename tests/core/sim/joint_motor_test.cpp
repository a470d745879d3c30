// JointMotor gives the very bits of Bullet's btMultiBodyJointMotor, with and without a ground
// contact, as a velocity motor and as a holding (position) motor, at the bound and below it.

#include "core/sim/joint_motor.hpp"

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cstring>
#include <type_traits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

namespace gac::sim {
namespace {

struct MotorCase {
  bool ground = true;
  btScalar max_impulse = btScalar(0.5);
  btScalar position_gain = 0;
};

/// A box with two hinged boxes hanging off it (a base and a chain of two links), falling
/// onto the ground or into the void while both hinges are driven; returns every joint
/// position and velocity and the base pose after 240 steps, as raw floats.
template <class Motor>
std::vector<btScalar> run(const MotorCase& c) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, -9.81f, 0));
  btStaticPlaneShape plane(btVector3(0, 1, 0), 0);
  btCollisionObject ground;
  ground.setCollisionShape(&plane);
  if (c.ground) world.addCollisionObject(&ground, btBroadphaseProxy::StaticFilter,
                                         btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  btBoxShape box(btVector3(0.2f, 0.5f, 0.2f));
  btVector3 inertia;
  box.calculateLocalInertia(1, inertia);
  btMultiBody body(2, 1, inertia, false, false);
  const btQuaternion same(0, 0, 0, 1);
  body.setupRevolute(0, 1, inertia, -1, same, btVector3(1, 0, 0), btVector3(0, -0.5f, 0), btVector3(0, -0.5f, 0), true);
  body.setupRevolute(1, 1, inertia, 0, same, btVector3(0, 0, 1), btVector3(0, -0.5f, 0), btVector3(0, -0.5f, 0), true);
  body.finalizeMultiDof();
  body.setBaseWorldTransform(btTransform(btQuaternion(btVector3(0, 0, 1), 0.3f), btVector3(0, 2.2f, 0)));
  world.addMultiBody(&body);
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  for (int link = -1; link < 2; ++link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&body, link);
    collider->setCollisionShape(&box);
    if (link < 0) body.setBaseCollider(collider.get());
    else body.getLink(link).m_collider = collider.get();
    world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    colliders.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> rotations;
  btAlignedObjectArray<btVector3> origins;
  body.updateCollisionObjectWorldTransforms(rotations, origins);
  std::vector<std::unique_ptr<Motor>> motors;
  for (int link = 0; link < 2; ++link) {
    std::unique_ptr<Motor> motor;
    if constexpr (std::is_same_v<Motor, JointMotor>) {
      motor = std::make_unique<Motor>(&body, link, c.max_impulse);
      motor->setPositionTarget(btScalar(0.2), c.position_gain);
    } else {
      motor = std::make_unique<Motor>(&body, link, btScalar(0), c.max_impulse);
      motor->setPositionTarget(btScalar(0.2), c.position_gain);
    }
    world.addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
  }
  for (int step = 0; step < 240; ++step) {
    motors[0]->setVelocityTarget(btScalar(step % 60 < 30 ? 3 : -3));
    motors[1]->setVelocityTarget(btScalar(step % 40 < 20 ? -2 : 2));
    world.stepSimulation(btScalar(1.0 / 240.0), 0, btScalar(1.0 / 240.0));
  }
  std::vector<btScalar> out;
  for (int link = 0; link < 2; ++link) {
    out.push_back(body.getJointPos(link));
    out.push_back(body.getJointVel(link));
  }
  for (int k = 0; k < 3; ++k) {
    out.push_back(body.getBasePos()[k]);
    out.push_back(body.getBaseVel()[k]);
    out.push_back(body.getBaseOmega()[k]);
  }
  for (auto& motor : motors) world.removeMultiBodyConstraint(motor.get());
  for (auto& collider : colliders) world.removeCollisionObject(collider.get());
  world.removeMultiBody(&body);
  if (c.ground) world.removeCollisionObject(&ground);
  return out;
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
