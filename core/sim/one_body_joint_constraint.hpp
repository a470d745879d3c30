#pragma once
// What JointMotor and JointLimit share: a one-degree-of-freedom joint constraint whose rows act
// on one multibody, with the world as the second body (as Bullet's point-to-world constraints
// are built), so the solver computes each row's response of the tree once, not twice; the
// response comes from the ResponseSolver's columns for this step (core/sim/unit_response.hpp).

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include "core/sim/response_solver.hpp"

namespace gac::sim {

class OneBodyJointConstraint : public btMultiBodyConstraint {
 public:
  int getIslandIdA() const override;
  int getIslandIdB() const override { return -1; }  // the world: no island
  void debugDraw(btIDebugDraw*) override {}

 protected:
  OneBodyJointConstraint(ResponseSolver& solver, btMultiBody* body, int link, int rows, int type)
      : btMultiBodyConstraint(body, nullptr, link, -1, rows, true, type), solver_(solver) {}

  /// Index of the joint's velocity in a row's Jacobian.
  int jointDof() const { return 6 + m_bodyA->getLink(m_linkA).m_dofOffset; }
  /// The joint's axis in world coordinates now.
  btVector3 jointAxisInWorld() const;
  /// A new row along `jacobian` (6 + dofs entries) against the world, set up as Bullet's
  /// fillMultiBodyConstraint sets up a row without position error (relaxation 1, no cfm):
  /// impulse within [lower, upper], towards the row velocity `desired_velocity`.
  btMultiBodySolverConstraint& addRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btScalar* jacobian, btScalar lower, btScalar upper,
                                      btScalar desired_velocity);

 private:
  ResponseSolver& solver_;
};

}  // namespace gac::sim
