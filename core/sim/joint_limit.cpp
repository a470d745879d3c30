#include "core/sim/joint_limit.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace gac::sim {

JointLimit::JointLimit(btMultiBody* body, int link, btScalar low, btScalar high)
    : btMultiBodyConstraint(body, nullptr, link, -1, 2, true, MULTIBODY_CONSTRAINT_LIMIT), low_(low), high_(high) {}

void JointLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  jacobianA(0)[dof] = 1;   // row 0, the low stop: the joint moving up is moving away from it
  jacobianA(1)[dof] = -1;  // row 1, the high stop
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointLimit::getIslandIdA() const {
  const btMultiBodyLinkCollider* collider = m_bodyA->getLink(m_linkA).m_collider;
  return collider ? collider->getIslandTag() : -1;
}

void JointLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar angle = m_bodyA->getJointPos(m_linkA);
  const btScalar gaps[2] = {angle - low_, high_ - angle};  // > 0: short of the stop
  const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
  const btVector3 axis = quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_topVec);
  for (int r = 0; r < 2; ++r) {
    const btScalar gap = gaps[r];
    if (gap > kSpeculativeMargin) continue;
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_solverBodyIdA = data.m_fixedBodyId;
    row.m_solverBodyIdB = data.m_fixedBodyId;
    const btVector3 none(0, 0, 0);
    const btScalar closing = fillMultiBodyConstraint(row, data, jacobianA(r), nullptr, none, none, none, none, 0, info,
                                                     0, m_maxAppliedImpulse);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = r;
    const btScalar direction = r ? btScalar(-1) : btScalar(1);
    row.m_contactNormal1.setZero();
    row.m_contactNormal2.setZero();
    row.m_relpos1CrossNormal = direction * axis;
    row.m_relpos2CrossNormal = -direction * axis;
    // Short of the stop: the joint may close at most the gap this step. Past it: Bullet's
    // push back (erp of the gap per step, split off above its penetration threshold).
    const btScalar velocity_error = -closing;
    if (gap > 0) {
      row.m_rhs = (velocity_error - gap / info.m_timeStep) * row.m_jacDiagABInv;
      row.m_rhsPenetration = 0;
      continue;
    }
    const bool split = info.m_splitImpulse && gap <= info.m_splitImpulsePenetrationThreshold;
    const btScalar erp = split ? info.m_erp2 : info.m_erp;
    const btScalar position_impulse = -gap * erp / info.m_timeStep * row.m_jacDiagABInv;
    const btScalar velocity_impulse = velocity_error * row.m_jacDiagABInv;
    row.m_rhs = split ? velocity_impulse : position_impulse + velocity_impulse;
    row.m_rhsPenetration = split ? position_impulse : 0;
  }
}

}  // namespace gac::sim
