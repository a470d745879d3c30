#include "core/sim/joint_motor.hpp"

namespace gac::sim {

JointMotor::JointMotor(ResponseSolver& solver, btMultiBody* body, int link, btScalar max_impulse)
    : OneBodyJointConstraint(solver, body, link, 1, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = max_impulse;
}

void JointMotor::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  jacobianA(0)[jointDof()] = 1;  // the joint's own velocity
  m_numDofsFinalized = m_jacSizeBoth;
}

void JointMotor::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_maxAppliedImpulse == btScalar(0)) return;  // a passive joint: no row at all
  const btScalar angle = m_bodyA->getJointPos(m_linkA);
  const btScalar velocity = m_bodyA->getJointVel(m_linkA);
  // Bullet's motor row, term for term (erp 1, kd 1), so the solver sees the same numbers.
  const btScalar position_term = (target_angle_ - angle) / info.m_timeStep;
  const btScalar desired = position_gain_ * position_term + velocity + (target_velocity_ - velocity);

  btMultiBodySolverConstraint& row =
      addRow(rows, data, jacobianA(0), -m_maxAppliedImpulse, m_maxAppliedImpulse, desired);
  row.m_orgDofIndex = 0;
  const btVector3 axis = jointAxisInWorld();
  row.m_contactNormal1.setZero();
  row.m_contactNormal2.setZero();
  row.m_relpos1CrossNormal = axis;
  row.m_relpos2CrossNormal = -axis;
}

}  // namespace gac::sim
