#include "core/sim/unit_response.hpp"

namespace gac::sim {

void UnitResponse::reset(const btMultiBody& body) {
  mass_.factor(body);
  size_ = mass_.size();
  columns_.resize(static_cast<std::size_t>(size_) * size_);
  known_.assign(size_, false);
}

const btScalar* UnitResponse::column(int k) {
  btScalar* out = &columns_[static_cast<std::size_t>(k) * size_];
  if (!known_[k]) {
    mass_.inverseColumn(k, out);
    known_[k] = true;
  }
  return out;
}

void UnitResponse::apply(const btScalar* jacobian, btScalar* delta) {
  bool first = true;
  for (int k = 0; k < size_; ++k) {
    const btScalar weight = jacobian[k];
    if (weight == btScalar(0)) continue;
    const btScalar* response = column(k);
    // The first term is assigned, not added to zero: a unit Jacobian (a joint's motor or
    // limit) copies its column.
    if (first)
      for (int i = 0; i < size_; ++i) delta[i] = weight * response[i];
    else
      for (int i = 0; i < size_; ++i) delta[i] += weight * response[i];
    first = false;
  }
  if (first)
    for (int i = 0; i < size_; ++i) delta[i] = 0;
}

RowSide addRowSide(btMultiBodyJacobianData& data, btMultiBody& body) {
  const int dofs = body.getNumDofs() + 6;
  RowSide side;
  side.velocity_index = body.getCompanionId();
  if (side.velocity_index < 0) {
    side.velocity_index = data.m_deltaVelocities.size();
    body.setCompanionId(side.velocity_index);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + dofs);
  }
  side.jacobian_index = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + dofs);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + dofs);
  side.jacobian = &data.m_jacobians[side.jacobian_index];
  return side;
}

btScalar respond(btMultiBodyJacobianData& data, const btMultiBody& body, const RowSide& side, UnitResponse& response) {
  const btScalar* jacobian = &data.m_jacobians[side.jacobian_index];
  btScalar* delta = &data.m_deltaVelocitiesUnitImpulse[side.jacobian_index];
  response.apply(jacobian, delta);
  btScalar inverse_mass = 0;
  for (int i = 0; i < body.getNumDofs() + 6; ++i) inverse_mass += jacobian[i] * delta[i];
  return inverse_mass;
}

btScalar rowVelocity(const btMultiBody& body, const btScalar* jacobian) {
  btScalar velocity = 0;
  for (int i = 0; i < body.getNumDofs() + 6; ++i) velocity += body.getVelocityVector()[i] * jacobian[i];
  return velocity;
}

}  // namespace gac::sim
