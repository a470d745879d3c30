#pragma once
// The animation an export writes: the genome simulated from the problem's start state
// with its trajectory recorded at the export's frame rate. The valuation plays no part, so
// the animation runs its whole length even where the task would abort it.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fitness/animation_problem.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::exports {

struct RecordingOptions {
  std::optional<double> fps;      // frames per second; default: the scene's playback rate
  std::optional<double> seconds;  // default: the task's duration
};

struct Recording {
  sim::Trajectory trajectory;     // frame k at the first physics step >= k / fps, plus the last instant
  bool blew_up = false;           // the physics blew up: the trajectory stops there
  std::string blow_up_reason;
};

/// What is wrong with `options` (fps must be in (0, 1000], seconds in (0, 100000]); empty when valid.
std::string checkRecordingOptions(const RecordingOptions& options);

/// The frames of an evenly spaced clip (frame k stands for time k / rate; it was sampled at
/// the first physics step at or after it): every frame but an extra last instant, for
/// formats that have no times of their own (BVH, video).
std::vector<std::size_t> evenlySpacedFrames(const sim::Trajectory& trajectory);

/// Simulates `genome` (problem.dimension() genes) and records every frame.
Recording recordAnimation(const fitness::AnimationProblem& problem, std::span<const double> genome,
                          const RecordingOptions& options = {});

}  // namespace gac::exports
