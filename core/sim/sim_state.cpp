#include "core/sim/sim_state.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/bullet_world.hpp"
#include "core/sim/contact_cache.hpp"
#include "core/util/hashing.hpp"

namespace gac::sim {

namespace {

// Contact points this close (length units) count as touching the ground.
constexpr btScalar kGroundContactDistance = btScalar(0.005);

}  // namespace

SimState::SimState(const Model& model) : model_(model), world_(std::make_unique<BulletWorld>(model)) { world_->build(); }

SimState::~SimState() = default;

void SimState::reset() { world_->build(); }

Diagnostics SimState::setStartState(const EnvironmentState& state, const std::string& file) {
  Diagnostics problems = checkEnvironmentState(model_, state, file);
  if (problems.hasErrors()) return problems;
  world_->start_state = state;
  world_->build();
  return problems;
}

void SimState::clearStartState() {
  world_->start_state.reset();
  world_->build();
}

bool SimState::hasStartState() const { return world_->start_state.has_value(); }

void SimState::step() {
  const btScalar h = btScalar(model_.scene.physics_step);
  world_->dynamics->stepSimulation(h, 0, h);
  ++world_->steps;
  world_->updateLimitViolation();
}

std::int64_t SimState::stepCount() const { return world_->steps; }

double SimState::time() const { return static_cast<double>(world_->steps) * model_.scene.physics_step; }

void SimState::setMotorTarget(int hinge, double velocity) {
  world_->motors[hinge]->setVelocityTarget(btScalar(velocity));
}

double SimState::jointAngle(int hinge) const {
  return world_->groupOf(hinge).getJointPos(model_.hinges[hinge].link);
}

double SimState::jointVelocity(int hinge) const {
  return world_->groupOf(hinge).getJointVel(model_.hinges[hinge].link);
}

double SimState::maxJointLimitViolation() const { return world_->max_limit_violation; }

void SimState::setMotorVelocity(int hinge, double velocity) {
  JointMotor& motor = *world_->motors[hinge];
  motor.setMaxAppliedImpulse(btScalar(model_.hinges[hinge].max_force * model_.scene.physics_step));
  motor.setPositionTarget(btScalar(world_->hold_angles[hinge]), 0);  // a pure velocity motor
  motor.setVelocityTarget(btScalar(velocity));
}

void SimState::setRagdoll(bool ragdoll) {
  world_->ragdoll = ragdoll;
  for (std::size_t h = 0; h < model_.hinges.size(); ++h) world_->configureMotor(static_cast<int>(h));
}

bool SimState::ragdoll() const { return world_->ragdoll; }

void SimState::fillFrame(SimFrame& frame) const {
  frame.resize(model_);
  frame.time = time();
  const BulletWorld& w = *world_;
  frame.total_kinetic_energy = 0.0;
  for (std::size_t g = 0; g < model_.groups.size(); ++g) {
    const ModelGroup& group = model_.groups[g];
    const btMultiBody& multibody = *w.multibodies[g];
    w.computeLinkStates(multibody);
    for (std::size_t k = 0; k < group.bodies.size(); ++k) {
      const int b = group.bodies[k];
      const ModelBody& body = model_.bodies[b];
      const btQuaternion rotation = w.world_to_local[k].inverse();
      const btVector3& omega = w.local_omega[k];
      const btVector3& velocity = w.local_velocity[k];
      frame.positions[b] = toVec3(w.local_origin[k] - quatRotate(rotation, toBt(body.com_offset)));
      frame.orientations[b] = toQuat(rotation);
      frame.linear_velocities[b] = toVec3(quatRotate(rotation, velocity));
      frame.angular_velocities[b] = toVec3(quatRotate(rotation, omega));
      const double energy = 0.5 * body.mass * velocity.length2() +
                            0.5 * (body.inertia.x * omega.x() * omega.x() + body.inertia.y * omega.y() * omega.y() +
                                   body.inertia.z * omega.z() * omega.z());
      frame.kinetic_energy[b] = energy;
      frame.total_kinetic_energy += energy;
    }
  }
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    const ModelBody& body = model_.bodies[b];
    frame.ground_contact[b] = 0;
    if (!body.is_static) continue;
    frame.positions[b] = body.position;
    frame.orientations[b] = body.orientation;
    frame.linear_velocities[b] = Vec3{};
    frame.angular_velocities[b] = Vec3{};
    frame.kinetic_energy[b] = 0.0;
  }
  Vec3 com;
  Vec3 com_velocity;
  for (int b : model_.com_bodies) {
    const ModelBody& body = model_.bodies[b];
    const btVector3 centre = toBt(frame.positions[b]) + quatRotate(toBt(frame.orientations[b]), toBt(body.com_offset));
    com = Vec3{com.x + body.mass * centre.x(), com.y + body.mass * centre.y(), com.z + body.mass * centre.z()};
    const Vec3& v = frame.linear_velocities[b];
    com_velocity = Vec3{com_velocity.x + body.mass * v.x, com_velocity.y + body.mass * v.y, com_velocity.z + body.mass * v.z};
  }
  const double inverse_mass = model_.total_mass > 0.0 ? 1.0 / model_.total_mass : 0.0;
  frame.com = Vec3{com.x * inverse_mass, com.y * inverse_mass, com.z * inverse_mass};
  frame.com_velocity = Vec3{com_velocity.x * inverse_mass, com_velocity.y * inverse_mass, com_velocity.z * inverse_mass};
  for (std::size_t h = 0; h < model_.hinges.size(); ++h) {
    frame.joint_angles[h] = jointAngle(static_cast<int>(h));
    frame.joint_velocities[h] = jointVelocity(static_cast<int>(h));
  }
  btCollisionDispatcher& dispatcher = *w.dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getInternalManifoldPointer()[m];
    const int a = manifold->getBody0()->getUserIndex();
    const int b = manifold->getBody1()->getUserIndex();
    if ((a == kGroundIndex) == (b == kGroundIndex)) continue;
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      touching = touching || manifold->getContactPoint(p).getDistance() <= kGroundContactDistance;
    if (touching) frame.ground_contact[a == kGroundIndex ? b : a] = 1;
  }
}

EnvironmentState SimState::captureState() const {
  EnvironmentState state;
  state.time = time();
  const BulletWorld& w = *world_;
  for (std::size_t g = 0; g < model_.groups.size(); ++g) {
    const ModelGroup& group = model_.groups[g];
    const btMultiBody& multibody = *w.multibodies[g];
    w.computeLinkStates(multibody);
    for (std::size_t k = 0; k < group.bodies.size(); ++k) {
      BodyState body;
      body.name = model_.bodies[group.bodies[k]].name;
      const btQuaternion to_local = k == 0 ? multibody.getWorldToBaseRot() : w.world_to_local[k];
      body.com_position = toArray(k == 0 ? multibody.getBasePos() : w.local_origin[k]);
      // The inverse of Bullet's world-to-local rotation, by exact negation of the vector part.
      body.orientation = {-to_local.x(), -to_local.y(), -to_local.z(), to_local.w()};
      const btQuaternion rotation = to_local.inverse();
      body.linear_velocity = toArray(k == 0 ? multibody.getBaseVel() : quatRotate(rotation, w.local_velocity[k]));
      body.angular_velocity = toArray(k == 0 ? multibody.getBaseOmega() : quatRotate(rotation, w.local_omega[k]));
      state.bodies.push_back(std::move(body));
    }
  }
  std::sort(state.bodies.begin(), state.bodies.end(), [&](const BodyState& a, const BodyState& b) {
    return *model_.findBody(a.name) < *model_.findBody(b.name);
  });
  for (std::size_t h = 0; h < model_.hinges.size(); ++h)
    state.joints.push_back(JointState{model_.hinges[h].name, jointAngle(static_cast<int>(h)),
                                      jointVelocity(static_cast<int>(h)), w.hold_angles[h]});
  state.contacts = captureContacts(w);
  return state;
}

std::uint64_t SimState::stateHash() const {
  Fnv1a64 hash;
  auto mixScalars = [&hash](const btScalar* values, int count) { hash.addBytes(values, sizeof(btScalar) * count); };
  hash.addBytes(&world_->steps, sizeof(world_->steps));
  for (const auto& multibody : world_->multibodies) {
    const btVector3& position = multibody->getBasePos();
    const btQuaternion& rotation = multibody->getWorldToBaseRot();
    mixScalars(&position[0], 3);
    const btScalar quat[4] = {rotation.x(), rotation.y(), rotation.z(), rotation.w()};
    mixScalars(quat, 4);
    // Base angular and linear velocity, then every joint velocity.
    mixScalars(multibody->getVelocityVector(), 6 + multibody->getNumDofs());
    for (int link = 0; link < multibody->getNumLinks(); ++link)
      if (multibody->getLink(link).m_posVarCount > 0) mixScalars(multibody->getJointPosMultiDof(link), 1);
  }
  return hash.value();
}

}  // namespace gac::sim
