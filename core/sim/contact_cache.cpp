#include "core/sim/contact_cache.hpp"

#include <map>
#include <utility>

namespace gac::sim {

namespace {

// Which btManifoldPoint field each ContactPointState field holds.
struct VectorField {
  std::array<double, 3> ContactPointState::*state;
  btVector3 btManifoldPoint::*bullet;
};
struct ScalarField {
  double ContactPointState::*state;
  btScalar btManifoldPoint::*bullet;
};
struct IntegerField {
  int ContactPointState::*state;
  int btManifoldPoint::*bullet;
};
const VectorField kVectorFields[] = {
    {&ContactPointState::local_point_a, &btManifoldPoint::m_localPointA},
    {&ContactPointState::local_point_b, &btManifoldPoint::m_localPointB},
    {&ContactPointState::world_point_a, &btManifoldPoint::m_positionWorldOnA},
    {&ContactPointState::world_point_b, &btManifoldPoint::m_positionWorldOnB},
    {&ContactPointState::normal_on_b, &btManifoldPoint::m_normalWorldOnB},
    {&ContactPointState::lateral_direction_1, &btManifoldPoint::m_lateralFrictionDir1},
    {&ContactPointState::lateral_direction_2, &btManifoldPoint::m_lateralFrictionDir2},
};
const ScalarField kScalarFields[] = {
    {&ContactPointState::distance, &btManifoldPoint::m_distance1},
    {&ContactPointState::friction, &btManifoldPoint::m_combinedFriction},
    {&ContactPointState::rolling_friction, &btManifoldPoint::m_combinedRollingFriction},
    {&ContactPointState::spinning_friction, &btManifoldPoint::m_combinedSpinningFriction},
    {&ContactPointState::restitution, &btManifoldPoint::m_combinedRestitution},
    {&ContactPointState::applied_impulse, &btManifoldPoint::m_appliedImpulse},
    {&ContactPointState::previous_rhs, &btManifoldPoint::m_prevRHS},
    {&ContactPointState::contact_cfm, &btManifoldPoint::m_contactCFM},
    {&ContactPointState::contact_erp, &btManifoldPoint::m_contactERP},
    {&ContactPointState::friction_cfm, &btManifoldPoint::m_frictionCFM},
};
const IntegerField kIntegerFields[] = {
    {&ContactPointState::part_a, &btManifoldPoint::m_partId0},
    {&ContactPointState::part_b, &btManifoldPoint::m_partId1},
    {&ContactPointState::index_a, &btManifoldPoint::m_index0},
    {&ContactPointState::index_b, &btManifoldPoint::m_index1},
    {&ContactPointState::flags, &btManifoldPoint::m_contactPointFlags},
    {&ContactPointState::lifetime, &btManifoldPoint::m_lifeTime},
};

ContactPointState toState(const btManifoldPoint& p) {
  ContactPointState s;
  for (const VectorField& f : kVectorFields) {
    const btVector3& v = p.*f.bullet;
    s.*f.state = {v.x(), v.y(), v.z()};
  }
  for (const ScalarField& f : kScalarFields) s.*f.state = p.*f.bullet;
  for (const IntegerField& f : kIntegerFields) s.*f.state = p.*f.bullet;
  s.lateral_impulses = {p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2};
  s.contact_motions = {p.m_contactMotion1, p.m_contactMotion2};
  return s;
}

btManifoldPoint toPoint(const ContactPointState& s) {
  btManifoldPoint p;
  for (const VectorField& f : kVectorFields) {
    const std::array<double, 3>& a = s.*f.state;
    p.*f.bullet = btVector3(btScalar(a[0]), btScalar(a[1]), btScalar(a[2]));
  }
  for (const ScalarField& f : kScalarFields) p.*f.bullet = btScalar(s.*f.state);
  for (const IntegerField& f : kIntegerFields) p.*f.bullet = s.*f.state;
  p.m_appliedImpulseLateral1 = btScalar(s.lateral_impulses[0]);
  p.m_appliedImpulseLateral2 = btScalar(s.lateral_impulses[1]);
  p.m_contactMotion1 = btScalar(s.contact_motions[0]);
  p.m_contactMotion2 = btScalar(s.contact_motions[1]);
  return p;
}

std::string nameOf(const Model& model, int body) { return body < 0 ? std::string() : model.bodies[body].name; }

int indexOf(const Model& model, const std::string& name) { return name.empty() ? kGroundIndex : *model.findBody(name); }

}  // namespace

std::vector<ContactState> captureContacts(const BulletWorld& world) {
  std::vector<ContactState> contacts;
  const btCollisionDispatcher& dispatcher = *world.dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    if (manifold.getNumContacts() == 0) continue;
    ContactState contact;
    contact.body_a = nameOf(world.model, manifold.getBody0()->getUserIndex());
    contact.body_b = nameOf(world.model, manifold.getBody1()->getUserIndex());
    for (int p = 0; p < manifold.getNumContacts(); ++p) contact.points.push_back(toState(manifold.getContactPoint(p)));
    contacts.push_back(std::move(contact));
  }
  return contacts;
}

int restoreContacts(BulletWorld& world, const std::vector<ContactState>& contacts) {
  // Make sure every saved pair is in the broadphase, even one whose boxes a fresh broadphase
  // would not yet see overlapping, then let Bullet create algorithms and manifolds.
  btOverlappingPairCache& pairs = *world.broadphase->getOverlappingPairCache();
  for (const ContactState& contact : contacts) {
    btBroadphaseProxy* a = world.collisionObjectOf(indexOf(world.model, contact.body_a))->getBroadphaseHandle();
    btBroadphaseProxy* b = world.collisionObjectOf(indexOf(world.model, contact.body_b))->getBroadphaseHandle();
    if (!pairs.findPair(a, b)) pairs.addOverlappingPair(a, b);
  }
  world.dynamics->performDiscreteCollisionDetection();

  std::map<std::pair<int, int>, btPersistentManifold*> manifolds;
  btCollisionDispatcher& dispatcher = *world.dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getInternalManifoldPointer()[m];
    manifold->clearManifold();
    manifolds[{manifold->getBody0()->getUserIndex(), manifold->getBody1()->getUserIndex()}] = manifold;
  }
  int lost = 0;
  for (const ContactState& contact : contacts) {
    const auto found = manifolds.find({indexOf(world.model, contact.body_a), indexOf(world.model, contact.body_b)});
    if (found == manifolds.end()) {
      ++lost;
      continue;
    }
    for (const ContactPointState& point : contact.points) found->second->addManifoldPoint(toPoint(point));
  }
  return lost;
}

}  // namespace gac::sim
