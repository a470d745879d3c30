#include "core/sim/joint_separation.hpp"

#include <algorithm>

#include "core/util/vec_math.hpp"

namespace gac::sim {

namespace {

/// The hinge's pivot as `body` carries it from the start pose into `frame`.
Vec3 carriedPivot(const Model& model, const ModelHinge& hinge, int body, const SimFrame& frame) {
  const ModelBody& start = model.bodies[static_cast<std::size_t>(body)];
  const Vec3 local = rotate(conjugate(start.orientation), hinge.anchor - start.position);
  const auto b = static_cast<std::size_t>(body);
  return frame.positions[b] + rotate(frame.orientations[b], local);
}

}  // namespace

double maxJointSeparation(const Model& model, const SimFrame& frame) {
  double worst = 0.0;
  for (const ModelHinge& hinge : model.hinges)
    worst = std::max(worst, length(carriedPivot(model, hinge, hinge.body0, frame) -
                                   carriedPivot(model, hinge, hinge.body1, frame)));
  return worst;
}

}  // namespace gac::sim
