#pragma once
// A multibody's mass matrix M, built and factorised with our own code so that the solver's
// inverse-mass columns (core/sim/unit_response.hpp) cost one factorisation per step instead of
// one of Bullet's passes over the tree per degree of freedom (docs/simulation.md, "Levers").
//
// M is in Bullet's coordinates: base angular velocity, base linear velocity (both in world
// axes, at the base's centre of mass), then the joints' degrees of freedom in Bullet's order;
// its pose is the one Bullet's last forward dynamics cached in the links (rotations from
// parent, offsets), which is what calcAccelerationDeltasMultiDof uses. M comes from the
// composite-rigid-body algorithm and is factorised M = L^T D L along the tree (no fill-in:
// L has an entry only where a degree of freedom hangs from another). All in double, rounded
// to btScalar once per column: forming M and inverting it loses digits where the tree has
// light links on heavy ones, which float would not have to spare.
//
// A fixed or kinematic base does not move (its columns and rows are zero, as in Bullet's
// pass); links made kinematic are not modelled (our worlds have none).

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

namespace gac::sim {

class MassMatrix {
 public:
  MassMatrix();
  ~MassMatrix();
  MassMatrix(MassMatrix&&) noexcept;
  MassMatrix& operator=(MassMatrix&&) noexcept;
  MassMatrix(const MassMatrix&) = delete;
  MassMatrix& operator=(const MassMatrix&) = delete;

  /// Builds and factorises M for `body` as its last forward dynamics left it.
  void factor(const btMultiBody& body);

  /// out = column k of M^-1 (size() entries): the velocity change of a unit impulse on degree
  /// of freedom k, what Bullet's calcAccelerationDeltasMultiDof gives up to rounding.
  void inverseColumn(int k, btScalar* out);

  /// 6 + the body's degrees of freedom.
  int size() const { return size_; }

 private:
  struct Body;  // per body, the base first: its place in the tree and its composite inertia

  void buildComposites(const btMultiBody& body);
  void fillJointRows(const btMultiBody& body);
  void fillBaseBlock(const btMultiBody& body);
  void factorise();
  double& at(int row, int col) { return lower_[static_cast<std::size_t>(row) * size_ + col]; }

  int size_ = 0;
  int first_ = 0;  // the first degree of freedom that moves: 6 for a fixed base, else 0
  std::vector<Body> bodies_;
  std::vector<int> parent_;    // per degree of freedom: the one it hangs from (-1: none)
  std::vector<double> lower_;  // size_ x size_: M's lower triangle, then L below the diagonal, D on it
  std::vector<double> work_;   // scratch: a column
};

}  // namespace gac::sim
