#include "core/sim/joint_limit.hpp"

namespace gac::sim {

JointLimit::JointLimit(ResponseSolver& solver, btMultiBody* body, int link, btScalar low, btScalar high)
    : OneBodyJointConstraint(solver, body, link, 2, MULTIBODY_CONSTRAINT_LIMIT), low_(low), high_(high) {}

void JointLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  jacobianA(0)[jointDof()] = 1;   // row 0, the low stop: the joint moving up is moving away from it
  jacobianA(1)[jointDof()] = -1;  // row 1, the high stop
  m_numDofsFinalized = m_jacSizeBoth;
}

void JointLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar angle = m_bodyA->getJointPos(m_linkA);
  const btScalar gaps[2] = {angle - low_, high_ - angle};  // > 0: short of the stop
  const btVector3 axis = jointAxisInWorld();
  for (int r = 0; r < 2; ++r) {
    const btScalar gap = gaps[r];
    if (gap > kSpeculativeMargin) continue;
    btMultiBodySolverConstraint& row = addRow(rows, data, jacobianA(r), 0, m_maxAppliedImpulse, 0);
    const btScalar closing = rowVelocity(*m_bodyA, jacobianA(r));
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
