#pragma once
// Playing a recorded animation in the viewport: where each body is at a time, and the
// looping clock that moves through it.

#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/trajectory.hpp"
#include "editor/viewport/render_list_builder.hpp"

namespace gac::editor {

/// Seconds from the first to the last recorded frame (0 for an empty trajectory).
double trajectoryDuration(const sim::Trajectory& trajectory);

/// Every body of `structure` at `time` seconds into `trajectory` (positions interpolated,
/// orientations normalised-lerped between the two nearest frames); empty if a body of the
/// structure is not in the trajectory.
std::vector<BodyPlacement> sampleTrajectory(const sim::Trajectory& trajectory, const Structure& structure, double time);

/// The clock of the viewport's animation: a time that loops over the animation's length.
struct PlaybackClock {
  double time = 0.0;    // seconds into the animation
  double speed = 1.0;   // animation seconds per real second
  bool playing = true;

  /// Moves on by `real_seconds` (when playing), wrapping around at `duration`.
  void advance(double real_seconds, double duration);
};

}  // namespace gac::editor
