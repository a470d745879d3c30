#include "editor/evolution/trajectory_playback.hpp"

#include <algorithm>
#include <cmath>

namespace gac::editor {

namespace {

Quat nlerp(const Quat& a, const Quat& b, double t) {
  // Take the shorter way round: q and -q are the same rotation.
  double sign = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0 ? -1.0 : 1.0;
  Quat q{a.x + (sign * b.x - a.x) * t, a.y + (sign * b.y - a.y) * t, a.z + (sign * b.z - a.z) * t,
         a.w + (sign * b.w - a.w) * t};
  double length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (length <= 0.0) return {};
  return {q.x / length, q.y / length, q.z / length, q.w / length};
}

}  // namespace

double trajectoryDuration(const sim::Trajectory& trajectory) {
  if (trajectory.frames.empty()) return 0.0;
  return trajectory.frames.back().time - trajectory.frames.front().time;
}

std::vector<BodyPlacement> sampleTrajectory(const sim::Trajectory& trajectory, const Structure& structure, double time) {
  if (trajectory.frames.empty()) return {};
  std::vector<std::size_t> slot;
  slot.reserve(structure.bodies.size());
  for (const Body& body : structure.bodies) {
    auto found = std::find(trajectory.body_names.begin(), trajectory.body_names.end(), body.name);
    if (found == trajectory.body_names.end()) return {};
    slot.push_back(static_cast<std::size_t>(found - trajectory.body_names.begin()));
  }
  // The frame at or before `time`, and the one after it (frames are in time order).
  const auto& frames = trajectory.frames;
  double at = frames.front().time + std::clamp(time, 0.0, trajectoryDuration(trajectory));
  auto after = std::upper_bound(frames.begin(), frames.end(), at,
                                [](double t, const sim::SimFrame& frame) { return t < frame.time; });
  std::size_t next = std::min(static_cast<std::size_t>(after - frames.begin()), frames.size() - 1);
  std::size_t previous = next > 0 ? next - 1 : 0;
  double span = frames[next].time - frames[previous].time;
  double t = span > 0.0 ? std::clamp((at - frames[previous].time) / span, 0.0, 1.0) : 0.0;

  std::vector<BodyPlacement> placements;
  placements.reserve(slot.size());
  for (std::size_t body : slot) {
    const sim::SimFrame& a = frames[previous];
    const sim::SimFrame& b = frames[next];
    if (body >= a.positions.size() || body >= b.positions.size() || body >= a.orientations.size() ||
        body >= b.orientations.size())
      return {};
    placements.push_back({lerp(a.positions[body], b.positions[body], t), nlerp(a.orientations[body], b.orientations[body], t)});
  }
  return placements;
}

void PlaybackClock::advance(double real_seconds, double duration) {
  if (duration <= 0.0) {
    time = 0.0;
    return;
  }
  if (!playing) {
    time = std::clamp(time, 0.0, duration);  // a scrubbed time stays where it was put
    return;
  }
  time = std::fmod(time + real_seconds * speed, duration);
  if (time < 0.0) time += duration;
}

}  // namespace gac::editor
