#pragma once
// What JointMotor and JointLimit share: a one-degree-of-freedom joint constraint whose rows act
// on one multibody, with the world as the second body (as Bullet's point-to-world constraints
// are built), so the solver computes each row's response of the tree once, not twice.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace gac::sim {

class OneBodyJointConstraint : public btMultiBodyConstraint {
 public:
  int getIslandIdA() const override;
  int getIslandIdB() const override { return -1; }  // the world: no island
  void debugDraw(btIDebugDraw*) override {}

 protected:
  OneBodyJointConstraint(btMultiBody* body, int link, int rows, int type)
      : btMultiBodyConstraint(body, nullptr, link, -1, rows, true, type) {}

  /// Index of the joint's velocity in a row's Jacobian.
  int jointDof() const { return 6 + m_bodyA->getLink(m_linkA).m_dofOffset; }
  /// The joint's axis in world coordinates now.
  btVector3 jointAxisInWorld() const;
  /// A new row whose second body is the world's fixed solver body, for fillMultiBodyConstraint.
  static btMultiBodySolverConstraint& addRow(btMultiBodyConstraintArray& rows, const btMultiBodyJacobianData& data);
};

}  // namespace gac::sim
