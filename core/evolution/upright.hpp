#pragma once
// Whether a character stays upright: which body must stay up, and how far it tilts.

#include <optional>

#include "core/fitness/valuation_plan.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::evolution {

/// The body that must stay upright: the task's first upright requirement's body, else the
/// body named "torso" when there is one; none (upright not applicable) otherwise. The one
/// place that chooses it.
std::optional<int> uprightBodyFor(const sim::Model& model, const fitness::ValuationPlan& plan);

/// The angle (degrees, 0..180) between the body's local +Y axis rotated to world by
/// `orientation` and world +Y; NaN when the orientation is not finite.
double tiltDegrees(const Quat& orientation);

/// The largest tilt of `body` over every frame of `trajectory`; NaN when some frame's
/// orientation is not finite (a blow-up), 0 for an empty trajectory.
double worstTiltDegrees(const sim::Trajectory& trajectory, int body);

}  // namespace gac::evolution
