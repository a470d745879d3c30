#include "core/sim/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/sim/controller.hpp"
#include "core/util/vec_math.hpp"

namespace gac::sim {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Sets every controlled joint's motor target for the control interval starting at `t`;
/// `frame` is the state at t (the gait controller's feedback reads it).
void applyController(const Model& model, const JointPatterns& patterns, double t, const SimFrame& frame,
                     SimState& state) {
  const std::size_t joints = model.controlled_hinges.size();
  if (joints == 0) return;
  const std::size_t step = timeStepAt(model, t);
  const double dt = model.control_interval;
  if (model.layout.kind == ControllerKind::Thesis) {
    for (std::size_t j = 0; j < joints; ++j)
      state.setMotorTarget(model.controlled_hinges[j], motorTargetVelocity(patterns.sinusoids[step * joints + j], t, dt));
    return;
  }
  const ControllerSettings& gait = model.controller;
  BalanceSignals signals{};
  if (model.balance_body >= 0) signals = balanceSignals(model, frame, model.balance_body, gait.balance.forward_speed);
  const std::size_t gains = model.layout.signals;
  for (std::size_t j = 0; j < joints; ++j) {
    const Sinusoid& sinusoid = patterns.sinusoids[step * joints + j];
    double feedback = 0.0;
    for (std::size_t k = 0; k < gains; ++k) {
      const BalanceSignal signal = model.balance_signals[k];
      feedback += balanceSignalWeight(model, j, signal, frame) * patterns.gains[j * gains + k] *
                  signals[static_cast<std::size_t>(signal)];
    }
    const int hinge = model.controlled_hinges[j];
    // Never aim past a limit: a motor driving into its stop pushes the joint through it.
    const ModelHinge& joint = model.hinges[static_cast<std::size_t>(hinge)];
    auto withinLimits = [&](double angle) {
      return joint.limited ? std::clamp(angle, joint.limit_low, joint.limit_high) : angle;
    };
    const double now = withinLimits(gaitPatternAngle(sinusoid, t, gait.ramp_seconds) + feedback);
    const double next = withinLimits(gaitPatternAngle(sinusoid, t + dt, gait.ramp_seconds) + feedback);
    const double error = now - frame.joint_angles[static_cast<std::size_t>(hinge)];
    state.setMotorTarget(hinge, (next - now) / dt + gait.tracking_gain * error);
  }
}

bool touchesWithNonFoot(const Model& model, const SimFrame& frame) {
  for (std::size_t b = 0; b < frame.ground_contact.size(); ++b)
    if (frame.ground_contact[b] && !model.is_foot[b]) return true;
  return false;
}

}  // namespace

std::string findBlowUp(const Model& model, const SimFrame& frame) {
  const double limit = model.scene.blow_up_speed;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const std::string& name = model.bodies[b].name;
    std::ostringstream reason;
    if (!finite(frame.positions[b]) || !finite(frame.linear_velocities[b]) || !finite(frame.angular_velocities[b]) ||
        !std::isfinite(frame.orientations[b].w)) {
      reason << "body \"" << name << "\" has a non-finite position or velocity at t = " << frame.time << " s";
      return reason.str();
    }
    const double speed = length(frame.linear_velocities[b]);
    if (speed > limit) {
      reason << "body \"" << name << "\" moves at " << speed << " units/s (blow-up speed " << limit << ") at t = "
             << frame.time << " s";
      return reason.str();
    }
  }
  return {};
}

SimResult simulate(const Model& model, std::span<const double> genome, SimState& state, const SimOptions& options,
                   SimObserver* observer) {
  const JointPatterns patterns = decodeGenome(model, genome);
  state.reset();
  const double h = model.scene.physics_step;
  const double seconds = options.seconds.value_or(model.duration);
  const auto total_steps = static_cast<std::int64_t>(std::llround(std::max(seconds, 0.0) / h));
  // The controller counts whole physics steps from the animation's start, so a continued
  // animation evaluates its sines at the very same times as an uninterrupted one.
  const auto clock_steps = static_cast<std::int64_t>(std::llround(std::max(options.clock_start, 0.0) / h));
  const double rate = options.playback_rate.value_or(model.scene.playback_rate);

  SimResult result;
  if (options.record_trajectory) {
    result.trajectory.emplace();
    result.trajectory->rate = rate;
    for (const ModelBody& body : model.bodies) result.trajectory->body_names.push_back(body.name);
    for (const ModelHinge& hinge : model.hinges) result.trajectory->joint_names.push_back(hinge.name);
    result.trajectory->frames.reserve(static_cast<std::size_t>(seconds * rate) + 2);
  }
  // Two frames: the current one and the last one known good (kept if the next blows up).
  SimFrame frames[2];
  frames[0].resize(model);
  frames[1].resize(model);
  int current = 0;
  std::int64_t next_sample = 0;  // index of the next trajectory frame
  auto sampleDue = [&](std::int64_t step) {
    return options.record_trajectory && static_cast<double>(step) * h + 1e-9 >= static_cast<double>(next_sample) / rate;
  };

  state.fillFrame(frames[current]);
  bool stop = observer && !observer->onControlTick(frames[current]);
  if (sampleDue(0)) {
    result.trajectory->frames.push_back(frames[current]);
    ++next_sample;
  }
  if (touchesWithNonFoot(model, frames[current])) ++result.non_foot_ground_contacts;
  result.stopped_early = stop;

  // The feedback reads the state at the control instant: the current frame, unless a
  // continued animation's control instants fall between the frames taken.
  SimFrame control_frame;
  const bool reads_state = model.layout.kind == ControllerKind::Gait;
  for (std::int64_t step = 0; step < total_steps && !stop; ++step) {
    const std::int64_t animation_step = clock_steps + step;
    if (animation_step % model.steps_per_control == 0) {
      const SimFrame* now = &frames[current];
      if (reads_state && now->time != state.time()) {
        state.fillFrame(control_frame);
        now = &control_frame;
      }
      applyController(model, patterns, static_cast<double>(animation_step) * h, *now, state);
    }
    state.step();
    const std::int64_t done = step + 1;
    const bool tick = done % model.steps_per_control == 0;
    const bool last = done == total_steps;
    const bool sample = sampleDue(done);
    if (!tick && !last && !sample) continue;
    const int previous = current;
    current = 1 - current;
    state.fillFrame(frames[current]);
    if (std::string reason = findBlowUp(model, frames[current]); !reason.empty()) {
      result.blew_up = true;
      result.blow_up_reason = std::move(reason);
      current = previous;
      break;
    }
    if (sample) {
      result.trajectory->frames.push_back(frames[current]);
      ++next_sample;
    }
    if (tick) {
      if (touchesWithNonFoot(model, frames[current])) ++result.non_foot_ground_contacts;
      if (observer && !observer->onControlTick(frames[current])) {
        stop = true;
        result.stopped_early = true;
      }
    }
    if (last && result.trajectory && result.trajectory->frames.back().time != frames[current].time)
      result.trajectory->frames.push_back(frames[current]);
  }
  result.steps = state.stepCount();
  result.max_joint_limit_violation_deg = degrees(std::max(0.0, state.maxJointLimitViolation()));
  if (!std::isfinite(result.max_joint_limit_violation_deg)) result.max_joint_limit_violation_deg = 0.0;
  result.final_frame = std::move(frames[current]);
  return result;
}

}  // namespace gac::sim
