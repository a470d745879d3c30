#include "core/fitness/desired_path.hpp"

#include <algorithm>

namespace gac::fitness {

void DesiredPath::addWaypoint(int axis, PathWaypoint waypoint) {
  auto& points = axes_[axis];
  auto position = std::upper_bound(points.begin(), points.end(), waypoint.time,
                                   [](double t, const PathWaypoint& p) { return t < p.time; });
  points.insert(position, waypoint);
}

Vec3 DesiredPath::at(double time) const { return {valueAt(0, time), valueAt(1, time), valueAt(2, time)}; }

double DesiredPath::valueAt(int axis, double time) const {
  const auto& points = axes_[axis];
  if (points.empty()) return 0.0;
  if (time <= points.front().time) return points.front().value;
  if (time >= points.back().time) return points.back().value;
  auto next = std::upper_bound(points.begin(), points.end(), time,
                               [](double t, const PathWaypoint& p) { return t < p.time; });
  auto previous = next - 1;
  const double span = next->time - previous->time;
  if (span <= 0.0) return next->value;
  const double fraction = (time - previous->time) / span;
  return previous->value + (next->value - previous->value) * fraction;
}

}  // namespace gac::fitness
