#pragma once
// Bullet's multibody constraint solver with rows whose responses come from each multibody's
// UnitResponse (core/sim/unit_response.hpp): one set of inverse-mass columns per step serves
// every contact, friction, motor and limit row instead of one pass over the tree per row. The
// contact and friction rows are set up as Bullet's solver sets them up (same normal, friction
// directions, error reduction, restitution, bounds), for the contacts our worlds have:
// multibody links against each other or against static objects, no rolling, spinning or
// anisotropic friction; any other manifold goes to Bullet's own conversion. The iterations are
// Bullet's. Same physics up to float rounding: the rows' responses are sums of columns of our
// own inverse mass matrix rather than one pass each.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <deque>

#include "core/sim/unit_response.hpp"

namespace gac::sim {

class ResponseSolver : public btMultiBodyConstraintSolver {
 public:
  /// `body`'s response as it is in this step's solve.
  UnitResponse& responseOf(const btMultiBody& body);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;

 private:
  struct Entry {
    const btMultiBody* body;
    unsigned generation;
    UnitResponse response;
  };

  /// Whether this solver sets up the manifold's rows (else Bullet's conversion does).
  static bool handles(const btPersistentManifold& manifold);
  void convertManifold(btPersistentManifold& manifold, const btContactSolverInfo& info);
  /// A contact (normal) row or a friction row along `direction` at `point`.
  void setUpContactRow(btMultiBodySolverConstraint& row, btPersistentManifold& manifold, btManifoldPoint& point,
                       const btVector3& direction, bool friction, const btContactSolverInfo& info);
  /// One side of a contact row; returns its share of the row's inverse effective mass.
  btScalar setUpContactSide(btMultiBodySolverConstraint& row, bool side_b, btMultiBody* body, int link, int solver_body,
                            const btVector3& position, const btVector3& direction);

  std::deque<Entry> responses_;  // per multibody seen; a deque keeps references stable
  unsigned generation_ = 0;      // one per solve (a step moves every body)
};

}  // namespace gac::sim
