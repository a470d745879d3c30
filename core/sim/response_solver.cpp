#include "core/sim/response_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace gac::sim {

namespace {

btMultiBodyLinkCollider* linkOf(const btCollisionObject* object) {
  return const_cast<btMultiBodyLinkCollider*>(btMultiBodyLinkCollider::upcast(object));
}

btVector3 linkOrigin(const btMultiBody& body, int link) {
  return link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
}

}  // namespace

UnitResponse& ResponseSolver::responseOf(const btMultiBody& body) {
  Entry* entry = nullptr;
  for (Entry& candidate : responses_)
    if (candidate.body == &body) entry = &candidate;
  if (!entry) entry = &responses_.emplace_back(Entry{&body, generation_ - 1, {}});
  if (entry->generation != generation_) {
    entry->response.reset(body);
    entry->generation = generation_;
  }
  return entry->response;
}

bool ResponseSolver::handles(const btPersistentManifold& manifold) {
  const btCollisionObject* objects[2] = {manifold.getBody0(), manifold.getBody1()};
  if (!linkOf(objects[0]) && !linkOf(objects[1])) return false;  // no multibody: Bullet's rigid-body rows
  for (const btCollisionObject* object : objects)
    if ((!linkOf(object) && btRigidBody::upcast(object)) || object->hasAnisotropicFriction()) return false;
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    const btManifoldPoint& point = manifold.getContactPoint(p);
    if (point.m_combinedRollingFriction > 0 || point.m_combinedSpinningFriction > 0) return false;
  }
  return true;
}

void ResponseSolver::convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) {
  ++generation_;
  for (int m = 0; m < count; ++m) {
    btPersistentManifold& manifold = *manifolds[m];
    if (handles(manifold)) convertManifold(manifold, info);
    else if (linkOf(manifold.getBody0()) || linkOf(manifold.getBody1())) convertMultiBodyContact(&manifold, info);
    else convertContact(&manifold, info);
  }
  // The joints' rows (JointMotor and JointLimit take their responses from responseOf()).
  for (int c = 0; c < m_tmpNumMultiBodyConstraints; ++c) {
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    m_tmpMultiBodyConstraints[c]->createConstraintRows(m_multiBodyNonContactConstraints, m_data, info);
  }
  // Bullet warm-starts these rows only with SOLVER_USE_ARTICULATED_WARMSTARTING, which our
  // worlds leave off (docs/simulation.md, "Levers").
  for (int r = 0; r < m_multiBodyNonContactConstraints.size(); ++r)
    m_multiBodyNonContactConstraints[r].m_appliedImpulse = 0;
}

void ResponseSolver::convertManifold(btPersistentManifold& manifold, const btContactSolverInfo& info) {
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    btManifoldPoint& point = manifold.getContactPoint(p);
    if (point.getDistance() > manifold.getContactProcessingThreshold()) {
      point.m_appliedImpulse = 0;  // what Bullet resets for a point it leaves out
      point.m_prevRHS = 0;
      continue;
    }
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints.expandNonInitializing();
    setUpContactRow(normal, manifold, point, point.m_normalWorldOnB, false, info);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();

    btPlaneSpace1(point.m_normalWorldOnB, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
    point.m_lateralFrictionDir1.normalize();
    point.m_lateralFrictionDir2.normalize();
    const bool two_directions = info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS;
    for (int d = 0; d < (two_directions ? 2 : 1); ++d) {
      btMultiBodySolverConstraint& friction = m_multiBodyFrictionContactConstraints.expandNonInitializing();
      friction.m_frictionIndex = normal_index;
      setUpContactRow(friction, manifold, point, d ? point.m_lateralFrictionDir2 : point.m_lateralFrictionDir1, true,
                      info);
    }
    if (two_directions && (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION))
      point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  }
}

btScalar ResponseSolver::setUpContactSide(btMultiBodySolverConstraint& row, bool side_b, btMultiBody* body, int link,
                                          int solver_body, const btVector3& position, const btVector3& direction) {
  // Bullet's convention: side A pushes along the direction, side B against it.
  const btVector3 along = side_b ? -direction : direction;
  btScalar inverse_mass = 0;
  btVector3 arm;
  if (body) {
    arm = position - linkOrigin(*body, link);
    const RowSide side = addRowSide(m_data, *body);
    body->fillContactJacobianMultiDof(link, position, along, side.jacobian, m_data.scratch_r, m_data.scratch_v,
                                      m_data.scratch_m);
    inverse_mass = respond(m_data, *body, side, responseOf(*body));
    (side_b ? row.m_jacBindex : row.m_jacAindex) = side.jacobian_index;
    (side_b ? row.m_deltaVelBindex : row.m_deltaVelAindex) = side.velocity_index;
  } else {
    arm = position - m_tmpSolverBodyPool[solver_body].getWorldTransform().getOrigin();
    (side_b ? row.m_angularComponentB : row.m_angularComponentA).setZero();  // static: it never moves
  }
  const btVector3 torque_axis = arm.cross(direction);
  if (side_b) {
    row.m_relpos2CrossNormal = -torque_axis;
    row.m_contactNormal2 = -direction;
  } else {
    row.m_relpos1CrossNormal = torque_axis;
    row.m_contactNormal1 = direction;
  }
  return inverse_mass;
}

void ResponseSolver::setUpContactRow(btMultiBodySolverConstraint& row, btPersistentManifold& manifold,
                                     btManifoldPoint& point, const btVector3& direction, bool friction,
                                     const btContactSolverInfo& info) {
  btCollisionObject* objects[2] = {const_cast<btCollisionObject*>(manifold.getBody0()),
                                   const_cast<btCollisionObject*>(manifold.getBody1())};
  btMultiBodyLinkCollider* links[2] = {linkOf(objects[0]), linkOf(objects[1])};
  btMultiBody* bodies[2] = {links[0] ? links[0]->m_multiBody : nullptr, links[1] ? links[1]->m_multiBody : nullptr};
  row.m_orgConstraint = nullptr;
  row.m_orgDofIndex = -1;
  row.m_originalContactPoint = &point;
  row.m_multiBodyA = bodies[0];
  row.m_multiBodyB = bodies[1];
  row.m_linkA = links[0] ? links[0]->m_link : -1;
  row.m_linkB = links[1] ? links[1]->m_link : -1;
  row.m_solverBodyIdA = bodies[0] ? -1 : getOrInitSolverBody(*objects[0], info.m_timeStep);
  row.m_solverBodyIdB = bodies[1] ? -1 : getOrInitSolverBody(*objects[1], info.m_timeStep);

  // Constraint force mixing and error reduction as Bullet picks them for a contact.
  btScalar cfm = friction ? info.m_frictionCFM : info.m_globalCfm;
  btScalar erp = friction ? info.m_frictionERP : info.m_erp2;
  const int flags = point.m_contactPointFlags;
  if (!friction) {
    if (flags & (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (flags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = point.m_contactCFM;
      if (flags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = point.m_contactERP;
    } else if (flags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      const btScalar denominator =
          btMax(info.m_timeStep * point.m_combinedContactStiffness1 + point.m_combinedContactDamping1,
                btScalar(SIMD_EPSILON));
      cfm = btScalar(1) / denominator;
      erp = info.m_timeStep * point.m_combinedContactStiffness1 / denominator;
    }
  }
  cfm *= btScalar(1) / info.m_timeStep;

  const btScalar inverse_mass =
      setUpContactSide(row, false, bodies[0], row.m_linkA, row.m_solverBodyIdA, point.getPositionWorldOnA(),
                       direction) +
      setUpContactSide(row, true, bodies[1], row.m_linkB, row.m_solverBodyIdB, point.getPositionWorldOnB(), direction);
  const btScalar relaxation = info.m_sor;
  const btScalar d = inverse_mass + cfm;
  row.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : btScalar(0);  // 0: a redundant row does nothing

  btScalar relative_velocity = 0;
  if (bodies[0]) relative_velocity += rowVelocity(*bodies[0], &m_data.m_jacobians[row.m_jacAindex]);
  if (bodies[1]) relative_velocity += rowVelocity(*bodies[1], &m_data.m_jacobians[row.m_jacBindex]);
  row.m_friction = point.m_combinedFriction;

  btScalar velocity_error = -relative_velocity;
  btScalar position_error = 0;
  if (friction) {
    const btScalar drift = (flags & BT_CONTACT_FLAG_FRICTION_ANCHOR)
                               ? (point.getPositionWorldOnA() - point.getPositionWorldOnB()).dot(direction)
                               : btScalar(0);
    position_error = -drift * erp / info.m_timeStep;
  } else {
    const btScalar restitution =
        btMax(restitutionCurve(relative_velocity, point.m_combinedRestitution, info.m_restitutionVelocityThreshold),
              btScalar(0));
    velocity_error = restitution - relative_velocity;
    const btScalar distance = point.getDistance() + info.m_linearSlop;
    if (distance > 0) velocity_error -= distance / info.m_timeStep;  // speculative: may close the gap
    else position_error = -distance * erp / info.m_timeStep;
  }
  row.m_rhs = position_error * row.m_jacDiagABInv + velocity_error * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0;
  row.m_lowerLimit = friction ? -row.m_friction : btScalar(0);
  row.m_upperLimit = friction ? row.m_friction : btScalar(1e10f);
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
}

}  // namespace gac::sim
