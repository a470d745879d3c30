#pragma once
// A hinge's angle limits as unilateral solver rows on one multibody, speculative: a row
// exists from shortly before the stop, so the joint is stopped at the limit instead of past it.
//
// Bullet's btMultiBodyJointLimitConstraint makes a row only once the joint is already past a
// limit and then pushes it back over the next steps: a joint swinging at 10 rad/s at 1/240 s
// goes 2.4 degrees through its stop. Over 200 random humanoid genomes the worst excursion was
// 2.65 degrees at 1/240 s (0.70 at 1/960 s). This limit allows the joint to close at most the
// gap left this step (the speculative contact of other engines), within kSpeculativeMargin of
// a stop; like JointMotor, its second body is the world, so each row costs one pass over the
// tree. Measured in docs/simulation.md ("Levers").

#include "core/sim/one_body_joint_constraint.hpp"

namespace gac::sim {

class JointLimit final : public OneBodyJointConstraint {
 public:
  /// Rows for the stops within this angle (rad) of the joint: far more than a joint moves in a
  /// physics step (0.1 rad per 1/240 s is 24 rad/s).
  static constexpr btScalar kSpeculativeMargin = btScalar(0.1);

  /// Limits `link`'s joint to [low, high] (radians).
  JointLimit(ResponseSolver& solver, btMultiBody* body, int link, btScalar low, btScalar high);

  void finalizeMultiDof() override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  btScalar low_;
  btScalar high_;
};

}  // namespace gac::sim
