#pragma once
// A multibody's velocity response to unit impulses, for the solver's rows. Bullet gives every
// row its response with a pass over the whole tree (calcAccelerationDeltasMultiDof), about
// 10 000 instructions for the humanoid, and a fallen humanoid has some 50 rows per step, most
// of them contact rows. The response is linear in the row's Jacobian: it is the inverse mass
// matrix times the Jacobian, so one column of that matrix per degree of freedom (computed when
// a row first needs it, from the body's mass matrix factorised once per step) serves every
// row of the step, and a row costs a sum over its Jacobian's nonzero entries. Measured in
// docs/simulation.md ("Levers").

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <vector>

#include "core/sim/mass_matrix.hpp"

namespace gac::sim {

class UnitResponse {
 public:
  /// Forgets the columns and factorises `body`'s mass matrix as the body is now (a new step
  /// has moved it).
  void reset(const btMultiBody& body);

  /// delta = the velocity change of a unit impulse along `jacobian` (both 6 + dofs long, in
  /// Bullet's order: base angular, base linear, joints).
  void apply(const btScalar* jacobian, btScalar* delta);

 private:
  /// The response to a unit impulse on degree of freedom k (solved the first time).
  const btScalar* column(int k);

  MassMatrix mass_;
  int size_ = 0;
  std::vector<btScalar> columns_;  // size_ x size_, column k from k * size_
  std::vector<bool> known_;        // per column: computed for the body as it is now
};

/// One body's side of a solver row: room for its Jacobian in `data`, filled by the caller.
struct RowSide {
  int jacobian_index;  // the row's m_jacAindex or m_jacBindex
  int velocity_index;  // the row's m_deltaVelAindex or m_deltaVelBindex
  btScalar* jacobian;  // 6 + dofs entries in data.m_jacobians, zero
};

/// Adds room for a row's Jacobian over `body` and its response in `data` (and, the first time
/// in a step, for the body's velocity change), as Bullet's rows do.
RowSide addRowSide(btMultiBodyJacobianData& data, btMultiBody& body);

/// Writes the response to the side's Jacobian beside it; returns Jacobian . response (the
/// side's share of the row's inverse effective mass).
btScalar respond(btMultiBodyJacobianData& data, const btMultiBody& body, const RowSide& side, UnitResponse& response);

/// Jacobian . the body's velocities: the row's relative velocity from this side.
btScalar rowVelocity(const btMultiBody& body, const btScalar* jacobian);

}  // namespace gac::sim
