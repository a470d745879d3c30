#pragma once
// How far apart a hinge's two bodies have put its pivot: zero for a joint that holds.

#include "core/sim/model.hpp"
#include "core/sim/sim_frame.hpp"

namespace gac::sim {

/// The largest distance (units), over every hinge, between its pivot as carried by body0 and
/// as carried by body1 in `frame`. Featherstone links cannot come apart, so this measures
/// float rounding; the fidelity benchmark checks it rather than assuming it.
double maxJointSeparation(const Model& model, const SimFrame& frame);

}  // namespace gac::sim
