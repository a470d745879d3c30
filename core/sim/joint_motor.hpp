#pragma once
// A hinge's velocity motor (optionally holding a position) as one solver row on one multibody.
//
// Bullet's btMultiBodyJointMotor names the multibody as both of its bodies, so the solver
// works out the response of the whole tree twice per motor and step (the second time to a
// zero Jacobian, which adds exactly nothing): in the humanoid's profile 17 % of the
// instructions went to motor rows. This motor is the same row (target velocity, position
// gain, impulse bound, erp 1, the same arithmetic) with the world as its second body, the
// way Bullet's own point-to-world constraints are built, so each row is set up and
// iterated once. Same bits as Bullet's motor: tests/core/sim/joint_motor_test.cpp.

#include "core/sim/one_body_joint_constraint.hpp"

namespace gac::sim {

class JointMotor final : public OneBodyJointConstraint {
 public:
  /// A motor on `link`'s joint (one degree of freedom), bounded by `max_impulse` per step.
  JointMotor(ResponseSolver& solver, btMultiBody* body, int link, btScalar max_impulse);

  /// The joint velocity (rad/s) the motor drives towards.
  void setVelocityTarget(btScalar velocity) { target_velocity_ = velocity; }
  /// Adds gain x (angle - joint angle) / step to the target velocity (gain 0: none).
  void setPositionTarget(btScalar angle, btScalar gain) {
    target_angle_ = angle;
    position_gain_ = gain;
  }

  void finalizeMultiDof() override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  btScalar target_velocity_ = 0;
  btScalar target_angle_ = 0;
  btScalar position_gain_ = 0;
};

}  // namespace gac::sim
