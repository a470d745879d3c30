#include "core/sim/bullet_world.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/contact_cache.hpp"

namespace gac::sim {

namespace {

// A limit is a hard stop: its impulse bound is far above anything a motor or contact needs.
constexpr btScalar kLimitMaxImpulse = btScalar(1e12);

// A holding motor asks for the velocity kp x (angle error) / step: it closes this fraction of
// the error per physics step (Bullet's kp with erp 1), within its max force; about 40 ms of
// time constant at 1/240 s. Measured holding the 11dof / humanoid still for 5 s (every joint
// uncontrolled): COM drift 0.006 / 0.003 units (0.90 / 0.17 with a velocity-only motor), and
// joint speed in the last 2 s 1e-4 rad/s; kp 0.3 and 1 drift a little less but jitter
// 3e-3 and 3e-2 rad/s, kp 0.03 drifts 0.016 (tests/core/sim/holding_test.cpp).
constexpr btScalar kHoldPositionGain = btScalar(0.1);

btVector3 fromArray(const std::array<double, 3>& a) {
  return btVector3(btScalar(a[0]), btScalar(a[1]), btScalar(a[2]));
}

// Solver rows only for contact points that touch (distance up to 1 mm), not for the points a
// manifold keeps up to its breaking distance: a box lying tilted on an edge has two points
// that touch and two that hover, and the hovering ones cost rows without pushing. -13 % of
// a fallen humanoid's instructions, fidelity kept. At 0 (only points at or past contact) a
// standing humanoid's feet rocked, its held joints at 0.15 rad/s (tests/core/sim/
// holding_test.cpp); at 1 mm it stands as with every point (docs/simulation.md, "Levers").
constexpr btScalar kContactProcessingThreshold = btScalar(0.001);

constexpr int kDynamicGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kDynamicMask = btBroadphaseProxy::AllFilter;
constexpr int kStaticMask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;

}  // namespace

bool ExcludedPairFilter::needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const {
  if ((a->m_collisionFilterGroup & b->m_collisionFilterMask) == 0 ||
      (b->m_collisionFilterGroup & a->m_collisionFilterMask) == 0)
    return false;
  const int body_a = static_cast<const btCollisionObject*>(a->m_clientObject)->getUserIndex();
  const int body_b = static_cast<const btCollisionObject*>(b->m_clientObject)->getUserIndex();
  return body_a < 0 || body_b < 0 || !model_.collisionExcluded(body_a, body_b);
}

btCollisionShape* BulletWorld::colliderShape(int body) const {
  return com_shifted[body] ? static_cast<btCollisionShape*>(com_shifted[body].get()) : shapes[body].get();
}

btCollisionObject* BulletWorld::collisionObjectOf(int body) const {
  if (body >= 0 && colliders[body]) return colliders[body].get();
  for (const auto& object : static_objects)
    if (object->getUserIndex() == body) return object.get();
  return nullptr;
}

btMultiBody& BulletWorld::groupOf(int hinge) const { return *multibodies[model.hinges[hinge].group]; }

void BulletWorld::makeShapes() {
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

btScalar BulletWorld::motorImpulse(int hinge) const {
  const ModelHinge& joint = model.hinges[hinge];
  if (ragdoll) return 0;
  if (joint.controlled < 0 && model.scene.uncontrolled_joints == UncontrolledJointMode::Passive) return 0;
  return btScalar(joint.max_force * model.scene.physics_step);
}

bool BulletWorld::holds(int hinge) const {
  return !ragdoll && model.hinges[hinge].controlled < 0 && model.scene.uncontrolled_joints == UncontrolledJointMode::Hold;
}

void BulletWorld::configureMotor(int hinge) {
  JointMotor& motor = *motors[hinge];
  motor.setMaxAppliedImpulse(motorImpulse(hinge));
  motor.setPositionTarget(btScalar(hold_angles[hinge]), holds(hinge) ? kHoldPositionGain : btScalar(0));
  motor.setVelocityTarget(0);
}

void BulletWorld::tearDown() {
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

void BulletWorld::build() {
  tearDown();
  dispatcher = std::make_unique<CanonicalDispatcher>(&configuration);
  broadphase = std::make_unique<btDbvtBroadphase>();
  broadphase->getOverlappingPairCache()->setOverlapFilterCallback(&filter);
  solver = std::make_unique<ResponseSolver>();
  dynamics = std::make_unique<CanonicalIslandWorld>(dispatcher.get(), broadphase.get(), solver.get(), &configuration);
  dynamics->setGravity(toBt(model.scene.gravity));
  dynamics->getSolverInfo().m_numIterations = model.scene.solver_iterations;
  // Bullet then leaves empty manifolds out of the solver and sorts the rest by (island,
  // body, body), a total order: the contact order no longer depends on how many stale
  // broadphase pairs the world's history left behind (docs/simulation.md).
  dynamics->getDispatchInfo().m_deterministicOverlappingPairs = true;
  steps = 0;
  max_limit_violation = 0.0;
  ragdoll = false;
  lost_contacts = 0;

  hold_angles.assign(model.hinges.size(), 0.0);
  addStaticObjects();
  colliders.resize(model.bodies.size());
  for (const ModelGroup& group : model.groups) addGroup(group);
  if (start_state) applyState(*start_state);
  for (auto& multibody : multibodies) multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  for (std::size_t b = 0; b < colliders.size(); ++b)
    if (colliders[b]) dynamics->addCollisionObject(colliders[b].get(), kDynamicGroup, kDynamicMask);
  addJointConstraints();
  if (start_state && !start_state->contacts.empty()) lost_contacts = restoreContacts(*this, start_state->contacts);
}

void BulletWorld::addStaticObjects() {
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

void BulletWorld::addGroup(const ModelGroup& group) {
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
    collider->setContactProcessingThreshold(kContactProcessingThreshold);
    if (link < 0) multibody->setBaseCollider(collider.get());
    else multibody->getLink(link).m_collider = collider.get();
    colliders[body] = std::move(collider);
  }
  multibodies.push_back(std::move(multibody));
}

void BulletWorld::addJointConstraints() {
  motors.clear();
  limits.clear();
  for (std::size_t h = 0; h < model.hinges.size(); ++h) {
    const ModelHinge& hinge = model.hinges[h];
    btMultiBody* multibody = multibodies[hinge.group].get();
    std::unique_ptr<JointLimit> limit;
    if (hinge.limited) {
      limit = std::make_unique<JointLimit>(*solver, multibody, hinge.link, btScalar(hinge.limit_low), btScalar(hinge.limit_high));
      limit->setMaxAppliedImpulse(kLimitMaxImpulse);
      dynamics->addMultiBodyConstraint(limit.get());
    }
    limits.push_back(std::move(limit));
    auto motor = std::make_unique<JointMotor>(*solver, multibody, hinge.link, motorImpulse(static_cast<int>(h)));
    dynamics->addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
    configureMotor(static_cast<int>(h));
  }
}

void BulletWorld::applyState(const EnvironmentState& state) {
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
    hold_angles[*hinge] = saved.hold_angle;
  }
}

void BulletWorld::updateLimitViolation() {
  for (std::size_t h = 0; h < model.hinges.size(); ++h) {
    const ModelHinge& hinge = model.hinges[h];
    if (!hinge.limited) continue;
    const double angle = groupOf(static_cast<int>(h)).getJointPos(hinge.link);
    const double violation = std::max(hinge.limit_low - angle, angle - hinge.limit_high);
    if (violation > max_limit_violation) max_limit_violation = violation;
  }
}

void BulletWorld::computeLinkStates(const btMultiBody& multibody) const {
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

}  // namespace gac::sim
