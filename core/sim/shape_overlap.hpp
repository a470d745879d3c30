#pragma once
// Whether two bodies' shapes intersect in their initial pose (used to keep bodies of one
// character that already touch at the start from colliding with each other).

#include "core/sim/model.hpp"

namespace gac::sim {

/// True when the shapes of `a` and `b`, each grown by `margin` (length units), intersect.
bool shapesOverlap(const ModelBody& a, const ModelBody& b, double margin);

}  // namespace gac::sim
