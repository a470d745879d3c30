#pragma once
// Bullet subclasses that make the order in which the solver sees contacts depend only on
// which pairs of bodies touch, never on the history of the broadphase (pairs found, lost and
// found again) or of the dispatcher (manifolds released by swapping in the last one). With
// them, a world rebuilt from a saved state, contacts included, continues bit for bit as the
// world that saved it would have (docs/simulation.md, "Contacts in the environment state").

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <vector>

namespace gac::sim {

/// A collision dispatcher that, after every collision-detection pass, sorts its contact
/// manifolds by the user indices of their two collision objects (our body indices, the
/// ground -1). Each of our pairs has one manifold (every compound has one child), so the
/// key is unique and the order canonical.
class CanonicalDispatcher : public btCollisionDispatcher {
 public:
  using btCollisionDispatcher::btCollisionDispatcher;

  void dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;

  /// Puts the manifolds in canonical order and renumbers each one's m_index1a (its place,
  /// which releaseManifold relies on).
  void sortManifolds();
};

/// A multibody world whose simulation islands are numbered canonically. Bullet numbers an
/// island by the root its union-find ends on, which depends on the order of the broadphase's
/// pair list; the solver then sorts contacts and joint constraints by island number with an
/// unstable quicksort, so a different numbering could reorder the contacts inside an island.
/// Here every island is numbered by its first member in the (fixed) collision-object order.
class CanonicalIslandWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

 protected:
  void calculateSimulationIslands() override;

 private:
  std::vector<int> root_of_;       // scratch per element: its union-find root
  std::vector<int> island_of_root_;  // scratch per root: the island's first element
};

}  // namespace gac::sim
