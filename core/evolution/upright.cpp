#include "core/evolution/upright.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/vec_math.hpp"

namespace gac::evolution {

std::optional<int> uprightBodyFor(const sim::Model& model, const fitness::ValuationPlan& plan) {
  if (!plan.upright.empty()) return static_cast<int>(plan.upright.front().body);
  return model.findBody("torso");
}

double tiltDegrees(const Quat& orientation) {
  const double norm = std::sqrt(orientation.x * orientation.x + orientation.y * orientation.y +
                                orientation.z * orientation.z + orientation.w * orientation.w);
  if (!std::isfinite(norm) || norm == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const Vec3 up = upAxis({orientation.x / norm, orientation.y / norm, orientation.z / norm, orientation.w / norm});
  // atan2 rather than acos: exact near 0 as well.
  return degrees(std::atan2(std::sqrt(up.x * up.x + up.z * up.z), up.y));
}

double worstTiltDegrees(const sim::Trajectory& trajectory, int body) {
  double worst = 0.0;
  for (const sim::SimFrame& frame : trajectory.frames) {
    const double tilt = tiltDegrees(frame.orientations.at(static_cast<std::size_t>(body)));
    if (std::isnan(tilt)) return tilt;
    worst = std::max(worst, tilt);
  }
  return worst;
}

}  // namespace gac::evolution
