#include "editor/app/frame_pacing.hpp"

#include <algorithm>

namespace gac::editor {

namespace {

constexpr double kMaxFrameRate = 60.0;        // no screen we target shows more (vsync is absent under Xvfb)
constexpr double kStillWaitSeconds = 0.25;    // a still view redraws this often (status messages expire)
constexpr double kEvolvingWaitSeconds = 0.5;  // live numbers of a run change once per generation

}  // namespace

FramePause nextFramePause(const FrameDemand& demand, int evolving_frame_rate, double seconds_since_frame_start) {
  double rate = 0.0;
  if (demand.interacting) rate = kMaxFrameRate;
  else if (demand.animation_rate_hz > 0.0) rate = std::min(demand.animation_rate_hz, kMaxFrameRate);
  if (rate > 0.0 && demand.evolution_running && evolving_frame_rate > 0)
    rate = std::min(rate, static_cast<double>(evolving_frame_rate));
  if (rate <= 0.0)
    return {demand.evolution_running ? kEvolvingWaitSeconds : kStillWaitSeconds, true};
  return {std::max(0.0, 1.0 / rate - seconds_since_frame_start), false};
}

}  // namespace gac::editor
