#include "core/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gac::sim {

namespace {

double mapGene(std::span<const double> genome, std::size_t index, const GeneRange& range) {
  const double gene = std::clamp(genome[index], 0.0, 1.0);
  return range.min + gene * (range.max - range.min);
}

}  // namespace

JointPatterns decodeGenome(const Model& model, std::span<const double> genome) {
  if (genome.size() != model.genomeLength())
    throw std::invalid_argument("genome has " + std::to_string(genome.size()) + " genes, the model needs " +
                                std::to_string(model.genomeLength()));
  const GenomeLayout& layout = model.layout;
  const std::size_t joints = model.controlled_hinges.size();
  JointPatterns patterns;
  patterns.sinusoids.resize(joints * model.time_steps.size());
  const bool gait = layout.kind == ControllerKind::Gait;
  for (std::size_t step = 0; step < model.time_steps.size(); ++step)
    for (std::size_t joint = 0; joint < joints; ++joint) {
      const std::size_t driver = gait ? layout.driver_joint[layout.driver_of[joint]] : joint;
      const JointGeneRanges& ranges = model.gene_ranges[driver];
      Sinusoid& s = patterns.sinusoids[step * joints + joint];
      s.amplitude = mapGene(genome, layout.amplitude(step, joint), ranges[0]);
      s.frequency = mapGene(genome, layout.frequency(step, joint), gait ? model.shared_frequency_range : ranges[1]);
      s.phase = mapGene(genome, layout.phase(step, joint), ranges[2]) + (layout.mirrored[joint] ? std::numbers::pi : 0.0);
      if (gait) s.offset = mapGene(genome, layout.offset(step, joint), model.offset_ranges[driver]);
    }
  const std::vector<BalanceSignal>& signals = model.balance_signals;
  patterns.gains.resize(joints * layout.signals);
  for (std::size_t joint = 0; joint < joints && layout.signals > 0; ++joint)
    for (std::size_t k = 0; k < layout.signals; ++k) {
      const double gain = mapGene(genome, layout.gain(joint, k), {-model.max_balance_gain, model.max_balance_gain});
      patterns.gains[joint * layout.signals + k] =
          layout.mirrored[joint] && isSidewaysSignal(signals[k]) ? -gain : gain;
    }
  return patterns;
}

double motorTargetVelocity(const Sinusoid& s, double t, double dt) {
  return s.amplitude * (std::sin(s.frequency * (t + dt) + s.phase) - std::sin(s.frequency * t + s.phase)) / dt;
}

double sinusoidDisplacement(const Sinusoid& s, double t) {
  return s.amplitude * (std::sin(s.frequency * t + s.phase) - std::sin(s.phase));
}

double gaitPatternAngle(const Sinusoid& s, double t, double ramp_seconds) {
  double ramp = ramp_seconds > 0.0 ? std::clamp(t / ramp_seconds, 0.0, 1.0) : 1.0;
  ramp = ramp * ramp * (3.0 - 2.0 * ramp);  // smoothstep: no jump in speed at either end
  return ramp * (s.offset + s.amplitude * std::sin(s.frequency * t + s.phase));
}

BalanceSignals balanceSignals(const Model& model, const SimFrame& frame, int body, double forward_speed) {
  const Vec3 up = upAxis(frame.orientations[body]);
  const Vec3& omega = frame.angular_velocities[body];
  double feet_z = 0.0;
  int feet_down = 0;
  for (std::size_t b = 0; b < model.is_foot.size(); ++b)
    if (model.is_foot[b] && frame.ground_contact[b]) {
      feet_z += frame.positions[b].z;
      ++feet_down;
    }
  const double com_offset = feet_down > 0 ? frame.com.z - feet_z / feet_down : 0.0;
  const double distance_error = frame.com.z - (model.initial_com.z + forward_speed * frame.time);
  const double height_error = frame.positions[body].y - model.bodies[static_cast<std::size_t>(body)].position.y;
  const Vec3 forward = rotate(frame.orientations[body], {0.0, 0.0, 1.0});
  // Turning about +X tips the up axis toward +Z; turning about -Z tips it toward +X.
  return {std::atan2(up.z, up.y),
          omega.x,
          frame.com_velocity.z - forward_speed,
          std::atan2(up.x, up.y),
          -omega.z,
          com_offset,
          distance_error,
          height_error,
          std::atan2(forward.x, forward.z),
          frame.com.x - model.initial_com.x};
}

double balanceSignalWeight(const Model& model, std::size_t joint, BalanceSignal signal, const SimFrame& frame) {
  if (!model.controller.balance.by_leg) return 1.0;
  const int foot = model.leg_foot[joint];
  if (foot < 0) return 1.0;
  const ModelBody& body = model.bodies[static_cast<std::size_t>(foot)];
  const double band = 2.0 * (body.shape == BodyShape::Sphere ? body.radius : body.half_extents.y);
  const double lift = frame.positions[static_cast<std::size_t>(foot)].y - body.position.y;
  const double stance = std::clamp(1.0 - lift / band, 0.0, 1.0);
  return isStanceSignal(signal) ? stance : 1.0 - stance;
}

std::size_t timeStepAt(const Model& model, double t) {
  const auto& starts = model.time_step_starts;
  const auto after = std::upper_bound(starts.begin(), starts.end(), t);
  return after == starts.begin() ? 0 : static_cast<std::size_t>(after - starts.begin()) - 1;
}

}  // namespace gac::sim
