#include "core/sim/canonical_order.hpp"

#include <algorithm>

namespace gac::sim {

void CanonicalDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                                    btDispatcher* dispatcher) {
  btCollisionDispatcher::dispatchAllCollisionPairs(pairs, info, dispatcher);
  sortManifolds();
}

void CanonicalDispatcher::sortManifolds() {
  const int count = m_manifoldsPtr.size();
  if (count == 0) return;
  btPersistentManifold** begin = &m_manifoldsPtr[0];
  std::sort(begin, begin + count, [](const btPersistentManifold* a, const btPersistentManifold* b) {
    const int a0 = a->getBody0()->getUserIndex();
    const int b0 = b->getBody0()->getUserIndex();
    if (a0 != b0) return a0 < b0;
    return a->getBody1()->getUserIndex() < b->getBody1()->getUserIndex();
  });
  for (int i = 0; i < count; ++i) m_manifoldsPtr[i]->m_index1a = i;
}

void CanonicalIslandWorld::calculateSimulationIslands() {
  btMultiBodyDynamicsWorld::calculateSimulationIslands();
  // Bullet's union-find holds one element per non-static object, in collision-object order,
  // with m_sz = the object's index in that array (STATIC_SIMULATION_ISLAND_OPTIMIZATION).
  btUnionFind& islands = getSimulationIslandManager()->getUnionFind();
  const int count = islands.getNumElements();
  root_of_.resize(count);
  island_of_root_.assign(count, -1);
  for (int k = 0; k < count; ++k) {
    root_of_[k] = islands.find(k);
    if (island_of_root_[root_of_[k]] < 0) island_of_root_[root_of_[k]] = k;
  }
  btCollisionObjectArray& objects = getCollisionObjectArray();
  for (int k = 0; k < count; ++k) {
    const int island = island_of_root_[root_of_[k]];
    islands.getElement(k).m_id = island;  // a flat forest: every element points at its island's first
    objects[islands.getElement(k).m_sz]->setIslandTag(island);
  }
}

}  // namespace gac::sim
