#include "core/sim/sim_state.hpp"

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <vector>

namespace gac::sim {

namespace {

// A limit is a hard stop: its impulse bound is far above anything a motor or contact needs.
constexpr btScalar kLimitMaxImpulse = btScalar(1e12);
// Contact points this close (length units) count as touching the ground.
constexpr btScalar kGroundContactDistance = btScalar(0.005);
// stepDebug never advances more than this per call (seconds), so a stall cannot snowball.
constexpr double kMaxDebugAdvance = 1.0;

btVector3 toBt(const Vec3& v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }
btQuaternion toBt(const Quat& q) { return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)); }
Vec3 toVec3(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Quat toQuat(const btQuaternion& q) { return {q.x(), q.y(), q.z(), q.w()}; }
std::array<double, 3> toArray(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 fromArray(const std::array<double, 3>& a) {
  return btVector3(btScalar(a[0]), btScalar(a[1]), btScalar(a[2]));
}

/// Keeps pairs the model excludes (joined, or touching at the start) out of the broadphase.
class ExcludedPairFilter : public btOverlapFilterCallback {
 public:
  explicit ExcludedPairFilter(const Model& model) : model_(model) {}
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
    if ((a->m_collisionFilterGroup & b->m_collisionFilterMask) == 0 ||
        (b->m_collisionFilterGroup & a->m_collisionFilterMask) == 0)
      return false;
    const int body_a = static_cast<const btCollisionObject*>(a->m_clientObject)->getUserIndex();
    const int body_b = static_cast<const btCollisionObject*>(b->m_clientObject)->getUserIndex();
    return body_a < 0 || body_b < 0 || !model_.collisionExcluded(body_a, body_b);
  }

 private:
  const Model& model_;
};

constexpr int kGroundIndex = -1;  // user index of the ground plane; bodies use their index
constexpr int kDynamicGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kDynamicMask = btBroadphaseProxy::AllFilter;
constexpr int kStaticMask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;

}  // namespace

/// Everything Bullet: shapes and the collision configuration live as long as the SimState;
/// the world and all its objects are rebuilt by every reset().
struct SimState::World {
  explicit World(const Model& model) : model(model), filter(model) { makeShapes(); }
  ~World() { tearDown(); }

  const Model& model;
  ExcludedPairFilter filter;
  btDefaultCollisionConfiguration configuration;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;      // per body: the body's own shape
  std::vector<std::unique_ptr<btCompoundShape>> com_shifted;  // per body: shape seen from the COM, if offset
  btStaticPlaneShape ground_shape{btVector3(0, 1, 0), 0};

  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> dynamics;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;          // per group
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per body (null when static)
  std::vector<std::unique_ptr<btCollisionObject>> static_objects;   // ground and static bodies
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;       // per hinge
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;  // per hinge (null if unlimited)

  std::optional<EnvironmentState> start_state;
  std::int64_t steps = 0;
  double max_limit_violation = 0.0;  // radians
  bool ragdoll = false;
  double debug_remainder = 0.0;      // seconds not yet stepped by stepDebug

  // Scratch for frames, sized once per reset.
  mutable btAlignedObjectArray<btQuaternion> world_to_local;
  mutable btAlignedObjectArray<btVector3> local_origin;
  mutable btAlignedObjectArray<btVector3> local_omega;
  mutable btAlignedObjectArray<btVector3> local_velocity;

  btCollisionShape* colliderShape(int body) const {
    return com_shifted[body] ? static_cast<btCollisionShape*>(com_shifted[body].get()) : shapes[body].get();
  }

  btMultiBody& groupOf(int hinge) const { return *multibodies[model.hinges[hinge].group]; }

  void makeShapes() {
    for (const ModelBody& body : model.bodies) {
      std::unique_ptr<btCollisionShape> shape;
      if (body.shape == BodyShape::Sphere) {
        shape = std::make_unique<btSphereShape>(btScalar(body.radius));
      } else {
        auto box = std::make_unique<btBoxShape>(toBt(body.half_extents));
        const double smallest = std::min({body.half_extents.x, body.half_extents.y, body.half_extents.z});
        box->setMargin(btScalar(std::min(0.04, 0.25 * smallest)));  // thin boxes keep their shape
        shape = std::move(box);
      }
      std::unique_ptr<btCompoundShape> shifted;
      if (!body.is_static && (body.com_offset.x != 0.0 || body.com_offset.y != 0.0 || body.com_offset.z != 0.0)) {
        // Bullet's link frame sits at the centre of mass; the shape sits at -com_offset from it.
        shifted = std::make_unique<btCompoundShape>(false, 1);
        btTransform local;
        local.setIdentity();
        local.setOrigin(-toBt(body.com_offset));
        shifted->addChildShape(local, shape.get());
      }
      shapes.push_back(std::move(shape));
      com_shifted.push_back(std::move(shifted));
    }
  }

  /// The motor's impulse bound per physics step: Bullet wants impulses, so torque x step.
  btScalar motorImpulse(int hinge) const {
    const ModelHinge& joint = model.hinges[hinge];
    if (ragdoll) return 0;
    if (joint.controlled < 0 && model.scene.uncontrolled_joints == UncontrolledJointMode::Passive) return 0;
    return btScalar(joint.max_force * model.scene.physics_step);
  }

  void tearDown() {
    dynamics.reset();  // unregisters every object while they and the broadphase still exist
    limits.clear();
    motors.clear();
    colliders.clear();
    static_objects.clear();
    multibodies.clear();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
  }

  void build() {
    tearDown();
    dispatcher = std::make_unique<btCollisionDispatcher>(&configuration);
    broadphase = std::make_unique<btDbvtBroadphase>();
    broadphase->getOverlappingPairCache()->setOverlapFilterCallback(&filter);
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    dynamics = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(), &configuration);
    dynamics->setGravity(toBt(model.scene.gravity));
    dynamics->getSolverInfo().m_numIterations = model.scene.solver_iterations;
    steps = 0;
    max_limit_violation = 0.0;
    ragdoll = false;
    debug_remainder = 0.0;

    addStaticObjects();
    colliders.resize(model.bodies.size());
    for (const ModelGroup& group : model.groups) addGroup(group);
    if (start_state) applyState(*start_state);
    for (auto& multibody : multibodies) multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
    for (std::size_t b = 0; b < colliders.size(); ++b)
      if (colliders[b]) dynamics->addCollisionObject(colliders[b].get(), kDynamicGroup, kDynamicMask);
    addJointConstraints();
  }

  void addStaticObjects() {
    const Scene& scene = model.scene;
    auto add = [&](btCollisionShape* shape, const btTransform& where, int user_index) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(shape);
      object->setWorldTransform(where);
      // Bullet multiplies the two objects' coefficients; dynamic bodies have friction 1, so a
      // contact with the ground gets the scene's friction. Bullet has one coefficient: the
      // scene's dynamic one (docs/simulation.md).
      object->setFriction(btScalar(scene.ground_dynamic_friction));
      object->setRestitution(btScalar(scene.ground_restitution));
      object->setUserIndex(user_index);
      dynamics->addCollisionObject(object.get(), kStaticGroup, kStaticMask);
      static_objects.push_back(std::move(object));
    };
    if (scene.has_ground) add(&ground_shape, btTransform::getIdentity(), kGroundIndex);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const ModelBody& body = model.bodies[b];
      if (body.is_static)
        add(shapes[b].get(), btTransform(toBt(body.orientation), toBt(body.position)), static_cast<int>(b));
    }
  }

  void addGroup(const ModelGroup& group) {
    const ModelBody& root = model.bodies[group.root_body];
    auto multibody = std::make_unique<btMultiBody>(static_cast<int>(group.links.size()), btScalar(root.mass),
                                                   toBt(root.inertia), false, false);
    for (std::size_t i = 0; i < group.links.size(); ++i) {
      const ModelLink& link = group.links[i];
      const ModelBody& body = model.bodies[link.body];
      if (link.hinge < 0)
        multibody->setupFixed(static_cast<int>(i), btScalar(body.mass), toBt(body.inertia), link.parent_link,
                              toBt(link.rot_parent_to_this), toBt(link.parent_com_to_pivot), toBt(link.pivot_to_com));
      else
        multibody->setupRevolute(static_cast<int>(i), btScalar(body.mass), toBt(body.inertia), link.parent_link,
                                 toBt(link.rot_parent_to_this), toBt(link.axis_in_link), toBt(link.parent_com_to_pivot),
                                 toBt(link.pivot_to_com), true);
    }
    multibody->finalizeMultiDof();
    multibody->setBaseWorldTransform(btTransform(toBt(root.orientation), toBt(root.com_position)));
    multibody->setLinearDamping(0);
    multibody->setAngularDamping(0);
    multibody->setHasSelfCollision(true);
    multibody->setCanSleep(false);
    dynamics->addMultiBody(multibody.get(), kDynamicGroup, kDynamicMask);

    for (int link = -1; link < static_cast<int>(group.links.size()); ++link) {
      const int body = link < 0 ? group.root_body : group.links[link].body;
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), link);
      collider->setCollisionShape(colliderShape(body));
      collider->setUserIndex(body);
      collider->setFriction(1);
      // Loose bodies (balls) bounce off the ground as the scene says; character bodies do not
      // bounce (Bullet multiplies restitutions; docs/simulation.md).
      collider->setRestitution(group.links.empty() ? 1 : 0);
      collider->setActivationState(DISABLE_DEACTIVATION);
      if (link < 0) multibody->setBaseCollider(collider.get());
      else multibody->getLink(link).m_collider = collider.get();
      colliders[body] = std::move(collider);
    }
    multibodies.push_back(std::move(multibody));
  }

  /// Each hinge's limit goes in before its motor: in that order the solver keeps the limit
  /// hard even against a strong motor (the other order let a 5000 N m motor push 85 degrees
  /// past a limit; measured in docs/simulation.md).
  void addJointConstraints() {
    motors.clear();
    limits.clear();
    for (std::size_t h = 0; h < model.hinges.size(); ++h) {
      const ModelHinge& hinge = model.hinges[h];
      btMultiBody* multibody = multibodies[hinge.group].get();
      std::unique_ptr<btMultiBodyJointLimitConstraint> limit;
      if (hinge.limited) {
        limit = std::make_unique<btMultiBodyJointLimitConstraint>(multibody, hinge.link, btScalar(hinge.limit_low),
                                                                  btScalar(hinge.limit_high));
        limit->setMaxAppliedImpulse(kLimitMaxImpulse);
        dynamics->addMultiBodyConstraint(limit.get());
      }
      limits.push_back(std::move(limit));
      auto motor = std::make_unique<btMultiBodyJointMotor>(multibody, hinge.link, btScalar(0), motorImpulse(static_cast<int>(h)));
      dynamics->addMultiBodyConstraint(motor.get());
      motors.push_back(std::move(motor));
    }
  }

  /// Puts every root body and hinge where `state` says (it was checked against the model).
  void applyState(const EnvironmentState& state) {
    for (const BodyState& saved : state.bodies) {
      const auto body = model.findBody(saved.name);
      if (!body || model.bodies[*body].link != -1 || model.bodies[*body].is_static) continue;
      btMultiBody& multibody = *multibodies[model.bodies[*body].group];
      multibody.setBasePos(fromArray(saved.com_position));
      const auto& q = saved.orientation;
      // Bullet stores the inverse rotation; negating the vector part is exact.
      multibody.setWorldToBaseRot(btQuaternion(btScalar(-q[0]), btScalar(-q[1]), btScalar(-q[2]), btScalar(q[3])));
      multibody.setBaseVel(fromArray(saved.linear_velocity));
      multibody.setBaseOmega(fromArray(saved.angular_velocity));
    }
    for (const JointState& saved : state.joints) {
      const auto hinge = model.findHinge(saved.name);
      if (!hinge) continue;
      btMultiBody& multibody = groupOf(*hinge);
      multibody.setJointPos(model.hinges[*hinge].link, btScalar(saved.angle));
      multibody.setJointVel(model.hinges[*hinge].link, btScalar(saved.velocity));
    }
  }

  void updateLimitViolation() {
    for (std::size_t h = 0; h < model.hinges.size(); ++h) {
      const ModelHinge& hinge = model.hinges[h];
      if (!hinge.limited) continue;
      const double angle = groupOf(static_cast<int>(h)).getJointPos(hinge.link);
      const double violation = std::max(hinge.limit_low - angle, angle - hinge.limit_high);
      if (violation > max_limit_violation) max_limit_violation = violation;
    }
  }

  /// World pose and local velocities of every link of `multibody` into the scratch arrays.
  void computeLinkStates(const btMultiBody& multibody) const {
    const int links = multibody.getNumLinks();
    world_to_local.resize(links + 1);
    local_origin.resize(links + 1);
    local_omega.resize(links + 1);
    local_velocity.resize(links + 1);
    world_to_local[0] = multibody.getWorldToBaseRot();
    local_origin[0] = multibody.getBasePos();
    for (int k = 0; k < links; ++k) {
      const int parent = multibody.getParent(k);
      world_to_local[k + 1] = multibody.getParentToLocalRot(k) * world_to_local[parent + 1];
      local_origin[k + 1] = local_origin[parent + 1] + quatRotate(world_to_local[k + 1].inverse(), multibody.getRVector(k));
    }
    multibody.compTreeLinkVelocities(&local_omega[0], &local_velocity[0]);
  }
};

SimState::SimState(const Model& model) : model_(model), world_(std::make_unique<World>(model)) { world_->build(); }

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
  world_->motors[hinge]->setMaxAppliedImpulse(btScalar(model_.hinges[hinge].max_force * model_.scene.physics_step));
  world_->motors[hinge]->setVelocityTarget(btScalar(velocity));
}

void SimState::setRagdoll(bool ragdoll) {
  world_->ragdoll = ragdoll;
  for (std::size_t h = 0; h < model_.hinges.size(); ++h) {
    world_->motors[h]->setMaxAppliedImpulse(world_->motorImpulse(static_cast<int>(h)));
    world_->motors[h]->setVelocityTarget(0);
  }
}

bool SimState::ragdoll() const { return world_->ragdoll; }

int SimState::stepDebug(double seconds) {
  const double h = model_.scene.physics_step;
  world_->debug_remainder = std::min(world_->debug_remainder + std::max(seconds, 0.0), kMaxDebugAdvance);
  int taken = 0;
  while (world_->debug_remainder >= h * (1.0 - 1e-9)) {
    step();
    world_->debug_remainder -= h;
    ++taken;
  }
  return taken;
}

void SimState::fillFrame(SimFrame& frame) const {
  frame.resize(model_);
  frame.time = time();
  const World& w = *world_;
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
  const World& w = *world_;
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
    state.joints.push_back(JointState{model_.hinges[h].name, jointAngle(static_cast<int>(h)), jointVelocity(static_cast<int>(h))});
  return state;
}

std::uint64_t SimState::stateHash() const {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  auto mix = [&hash](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash ^= bytes[i];
      hash *= 0x100000001b3ULL;
    }
  };
  auto mixScalars = [&mix](const btScalar* values, int count) { mix(values, sizeof(btScalar) * count); };
  mix(&world_->steps, sizeof(world_->steps));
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
  return hash;
}

Diagnostics checkEnvironmentState(const Model& model, const EnvironmentState& state, const std::string& file) {
  Diagnostics problems;
  auto at = [&](const std::string& element) { return SourceRef{file, 0, element}; };
  auto finiteAll = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  if (!std::isfinite(state.time)) problems.error(at("/time"), "time must be finite");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    const BodyState& body = state.bodies[i];
    const std::string element = "/bodies/" + std::to_string(i);
    const auto index = model.findBody(body.name);
    if (!index) {
      problems.error(at(element), "body \"" + body.name + "\" is not a body of this structure");
      continue;
    }
    if (model.bodies[*index].is_static) {
      problems.error(at(element), "body \"" + body.name + "\" is static in this structure");
      continue;
    }
    if (!seen.insert(body.name).second) problems.error(at(element), "body \"" + body.name + "\" appears twice");
    if (!finiteAll(body.com_position) || !finiteAll(body.orientation) || !finiteAll(body.linear_velocity) ||
        !finiteAll(body.angular_velocity))
      problems.error(at(element), "body \"" + body.name + "\" has a non-finite number");
    const auto& q = body.orientation;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(norm - 1.0) > 1e-3)
      problems.error(at(element), "body \"" + body.name + "\" orientation is not a unit quaternion");
  }
  for (const ModelGroup& group : model.groups)
    for (int b : group.bodies)
      if (!seen.count(model.bodies[b].name))
        problems.error(at("/bodies"), "body \"" + model.bodies[b].name + "\" of the structure is missing");
  std::set<std::string> joints_seen;
  for (std::size_t i = 0; i < state.joints.size(); ++i) {
    const JointState& joint = state.joints[i];
    const std::string element = "/joints/" + std::to_string(i);
    if (!model.findHinge(joint.name)) {
      problems.error(at(element), "joint \"" + joint.name + "\" is not a hinge of this structure");
      continue;
    }
    if (!joints_seen.insert(joint.name).second) problems.error(at(element), "joint \"" + joint.name + "\" appears twice");
    if (!std::isfinite(joint.angle) || !std::isfinite(joint.velocity))
      problems.error(at(element), "joint \"" + joint.name + "\" has a non-finite number");
  }
  for (const ModelHinge& hinge : model.hinges)
    if (!joints_seen.count(hinge.name))
      problems.error(at("/joints"), "joint \"" + hinge.name + "\" of the structure is missing");
  return problems;
}

}  // namespace gac::sim
