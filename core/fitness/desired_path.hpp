#pragma once
// The path a limited body should follow (thesis A.2, Max_distance_accepted): per axis a
// piecewise linear curve from its start through the key-poses that target it to its goal.

#include <vector>

#include "core/model/vec3.hpp"

namespace gac::fitness {

/// A point the desired path passes through on one axis.
struct PathWaypoint {
  double time = 0.0;   // seconds
  double value = 0.0;  // position on the axis (units)
};

/// Per-axis piecewise linear curves; before the first and after the last waypoint the
/// path holds that waypoint's value.
class DesiredPath {
 public:
  /// Adds a waypoint on `axis` (0 = x, 1 = y, 2 = z); waypoints may come in any order.
  void addWaypoint(int axis, PathWaypoint waypoint);
  /// The desired position at `time` (seconds); axes without waypoints are 0.
  Vec3 at(double time) const;

 private:
  double valueAt(int axis, double time) const;
  std::vector<PathWaypoint> axes_[3];
};

}  // namespace gac::fitness
