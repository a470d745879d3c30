#pragma once
// Internal to core/sim: Bullet's contact caches (persistent manifolds) to and from the plain
// data of an environment state, so a world rebuilt from a saved state continues with the
// very contacts, warm-starting impulses and point lifetimes the saved world had.

#include <vector>

#include "core/sim/bullet_world.hpp"
#include "core/sim/environment_state.hpp"

namespace gac::sim {

/// Every manifold of `world` that holds points, in the dispatcher's canonical order.
std::vector<ContactState> captureContacts(const BulletWorld& world);

/// Creates the pairs, algorithms and manifolds of `contacts` in the freshly built `world`
/// (one collision-detection pass), then replaces every manifold's points with the saved
/// ones exactly; manifolds not saved are emptied. Returns how many saved contacts found no
/// manifold (docs/simulation.md says when that can happen and why it does not matter).
int restoreContacts(BulletWorld& world, const std::vector<ContactState>& contacts);

}  // namespace gac::sim
