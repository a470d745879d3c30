#pragma once
// A small Bullet multibody world built with plain Bullet calls for the solver tests: a box with
// a chain of two hinged boxes (hinges about x and z) over an optional ground plane.

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

namespace gac::sim::test {

struct BoxChainStart {
  btScalar tilt = 0.3f;    // the base's rotation about z (rad)
  btScalar height = 2.2f;  // the base's height
  btVector3 velocity{0, 0, 0};
  btVector3 spin{0, 0, 0};
  btScalar joint_speeds[2] = {0, 0};
};

struct BoxChain {
  BoxChain(btMultiBodyConstraintSolver& solver, bool ground, const BoxChainStart& start = {})
      : world(&dispatcher, &broadphase, &solver, &configuration) {
    world.setGravity(btVector3(0, -9.81f, 0));
    plane_object.setCollisionShape(&plane);
    plane_object.setFriction(0.8f);
    if (ground)
      world.addCollisionObject(&plane_object, btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    const btQuaternion same(0, 0, 0, 1);
    body.setupRevolute(0, 1, inertia, -1, same, btVector3(1, 0, 0), btVector3(0, -0.5f, 0), btVector3(0, -0.5f, 0),
                       true);
    body.setupRevolute(1, 1, inertia, 0, same, btVector3(0, 0, 1), btVector3(0, -0.5f, 0), btVector3(0, -0.5f, 0),
                       true);
    body.finalizeMultiDof();
    body.setBaseWorldTransform(
        btTransform(btQuaternion(btVector3(0, 0, 1), start.tilt), btVector3(0, start.height, 0)));
    body.setBaseVel(start.velocity);
    body.setBaseOmega(start.spin);
    for (int link = 0; link < 2; ++link) body.setJointVel(link, start.joint_speeds[link]);
    body.setCanSleep(false);
    world.addMultiBody(&body);
    for (int link = -1; link < 2; ++link) {
      auto collider = std::make_unique<btMultiBodyLinkCollider>(&body, link);
      collider->setCollisionShape(&box);
      collider->setFriction(1);
      if (link < 0) body.setBaseCollider(collider.get());
      else body.getLink(link).m_collider = collider.get();
      world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
      colliders.push_back(std::move(collider));
    }
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
    body.updateCollisionObjectWorldTransforms(rotations, origins);
  }
  ~BoxChain() {
    for (auto& collider : colliders) world.removeCollisionObject(collider.get());
    world.removeMultiBody(&body);
    world.removeCollisionObject(&plane_object);
  }
  BoxChain(const BoxChain&) = delete;
  BoxChain& operator=(const BoxChain&) = delete;

  void step() { world.stepSimulation(btScalar(1.0 / 240.0), 0, btScalar(1.0 / 240.0)); }

  /// Whether any body touches anything now.
  bool touching() {
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m)
      if (dispatcher.getManifoldByIndexInternal(m)->getNumContacts() > 0) return true;
    return false;
  }

  /// Joint positions and velocities, then base position, velocity and angular velocity
  /// interleaved per axis (x: 4-6, y: 7-9, z: 10-12), as raw floats.
  std::vector<btScalar> state() const {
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
    return out;
  }

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyDynamicsWorld world;
  btStaticPlaneShape plane{btVector3(0, 1, 0), 0};
  btCollisionObject plane_object;
  btBoxShape box{btVector3(0.2f, 0.5f, 0.2f)};
  btVector3 inertia = [this] {
    btVector3 i;
    box.calculateLocalInertia(1, i);
    return i;
  }();
  btMultiBody body{2, 1, inertia, false, false};
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
};

}  // namespace gac::sim::test
