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
                                                            const btMultiBodyJacobianData& data) {
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  return row;
}

}  // namespace gac::sim
