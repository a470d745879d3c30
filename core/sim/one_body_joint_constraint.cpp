#include "core/sim/one_body_joint_constraint.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace gac::sim {

int OneBodyJointConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* collider = m_bodyA->getLink(m_linkA).m_collider;
  return collider ? collider->getIslandTag() : -1;
}

btVector3 OneBodyJointConstraint::jointAxisInWorld() const {
  const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
  return quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_topVec);
}

btMultiBodySolverConstraint& OneBodyJointConstraint::addRow(btMultiBodyConstraintArray& rows,
                                                            btMultiBodyJacobianData& data, const btScalar* jacobian,
                                                            btScalar lower, btScalar upper, btScalar desired_velocity) {
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  row.m_multiBodyA = m_bodyA;
  row.m_multiBodyB = nullptr;
  row.m_linkA = m_linkA;
  row.m_linkB = -1;
  row.m_orgConstraint = this;
  const RowSide side = addRowSide(data, *m_bodyA);
  for (int i = 0; i < m_bodyA->getNumDofs() + 6; ++i) side.jacobian[i] = jacobian[i];
  row.m_jacAindex = side.jacobian_index;
  row.m_deltaVelAindex = side.velocity_index;
  const btScalar inverse_mass = respond(data, *m_bodyA, side, solver_.responseOf(*m_bodyA));
  row.m_jacDiagABInv = inverse_mass > SIMD_EPSILON ? btScalar(1) / inverse_mass : btScalar(0);
  row.m_angularComponentB.setZero();  // the world never moves
  const btScalar velocity = rowVelocity(*m_bodyA, side.jacobian);
  row.m_friction = 0;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
  row.m_rhs = (desired_velocity - velocity) * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0;
  row.m_cfm = 0;
  row.m_lowerLimit = lower;
  row.m_upperLimit = upper;
  return row;
}

}  // namespace gac::sim
