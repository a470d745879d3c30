#include "core/export/animation_recording.hpp"

#include <cmath>

#include "core/util/number_format.hpp"

namespace gac::exports {

std::string checkRecordingOptions(const RecordingOptions& options) {
  if (options.fps && !(*options.fps > 0.0 && *options.fps <= 1000.0))
    return "--fps must be in (0, 1000], got " + formatNumber(*options.fps);
  if (options.seconds && !(*options.seconds > 0.0 && *options.seconds <= 1e5))
    return "--seconds must be in (0, 100000], got " + formatNumber(*options.seconds);
  return {};
}

std::vector<std::size_t> evenlySpacedFrames(const sim::Trajectory& trajectory) {
  std::vector<std::size_t> frames;
  // The recorder takes frame k at the first physics step at or after k / rate, and adds the
  // animation's last instant when that comes before the next frame's time: leave that out.
  for (std::size_t f = 0; f < trajectory.frames.size(); ++f) {
    const double due = static_cast<double>(frames.size()) / trajectory.rate;
    if (trajectory.frames[f].time + 1e-9 >= due) frames.push_back(f);
  }
  return frames;
}

Recording recordAnimation(const fitness::AnimationProblem& problem, std::span<const double> genome,
                          const RecordingOptions& options) {
  auto state = problem.makeState();
  sim::SimOptions sim_options;
  sim_options.record_trajectory = true;
  sim_options.playback_rate = options.fps;
  sim_options.seconds = options.seconds;
  sim::SimResult result = sim::simulate(problem.model(), genome, *state, sim_options);
  Recording recording;
  recording.trajectory = std::move(*result.trajectory);
  recording.blew_up = result.blew_up;
  recording.blow_up_reason = std::move(result.blow_up_reason);
  return recording;
}

}  // namespace gac::exports
