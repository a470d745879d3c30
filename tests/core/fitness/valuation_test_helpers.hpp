#pragma once
// Hand-built trajectories for valuation tests, and the plan and terms they are valued by.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/fitness/pose_sample.hpp"
#include "core/fitness/valuation.hpp"

namespace gac::fitness::testing {

/// The plan of `task` for a structure of `bodies` (a test failure if it does not compile).
inline ValuationPlan compiledPlan(const Task& task, const std::vector<std::string>& bodies) {
  auto plan = ValuationPlan::compile(task, bodies);
  EXPECT_TRUE(plan.ok()) << plan.diagnostics().toString();
  return plan.value();
}

/// The value of the term called `name` (a test failure, and NaN, if the plan has none).
inline double termOf(const ValuationPlan& plan, const Valuation& valuation, const std::string& name) {
  for (std::size_t i = 0; i < plan.term_names.size(); ++i)
    if (plan.term_names[i] == name) return valuation.terms[i];
  ADD_FAILURE() << "no term " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

/// Samples every `dt` seconds from 0 to `duration` of bodies whose positions and velocities
/// are given functions of time; the COM is the mean of the bodies, kinetic energy 1/2 v^2.
inline std::vector<PoseSample> makeTrajectory(double duration, double dt, std::size_t bodies,
                                              const std::function<Vec3(std::size_t, double)>& position,
                                              const std::function<Vec3(std::size_t, double)>& velocity) {
  std::vector<PoseSample> samples;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i <= steps; ++i) {
    PoseSample sample;
    sample.time = i * dt;
    for (std::size_t b = 0; b < bodies; ++b) {
      const Vec3 p = position(b, sample.time);
      const Vec3 v = velocity(b, sample.time);
      sample.body_positions.push_back(p);
      sample.body_velocities.push_back(v);
      sample.kinetic_energy.push_back(0.5 * (v.x * v.x + v.y * v.y + v.z * v.z));
      sample.com_position = {sample.com_position.x + p.x / bodies, sample.com_position.y + p.y / bodies,
                             sample.com_position.z + p.z / bodies};
      sample.com_velocity = {sample.com_velocity.x + v.x / bodies, sample.com_velocity.y + v.y / bodies,
                             sample.com_velocity.z + v.z / bodies};
    }
    samples.push_back(sample);
  }
  return samples;
}

/// One body moving along +Z at `speed` from (0, 1, 0), sampled every `dt` for `duration`.
inline std::vector<PoseSample> walkForward(double speed, double duration = 5.0, double dt = 0.1) {
  return makeTrajectory(
      duration, dt, 1, [speed](std::size_t, double t) { return Vec3{0.0, 1.0, speed * t}; },
      [speed](std::size_t, double) { return Vec3{0.0, 0.0, speed}; });
}

}  // namespace gac::fitness::testing

#include "core/model/task.hpp"

namespace gac::fitness::testing {

inline PositionGoal positionGoal(const std::string& body, Vec3 target, bool absolute = false) {
  PositionGoal goal;
  goal.body = body;
  goal.target = target;
  goal.absolute = absolute;
  return goal;
}

inline KeyPoseTarget keyTarget(const std::string& body, Vec3 position, bool absolute) {
  KeyPoseTarget target;
  target.body = body;
  target.position = position;
  target.absolute = absolute;
  return target;
}

inline KeyPose keyPose(double time, std::vector<KeyPoseTarget> targets) {
  KeyPose pose;
  pose.time = time;
  pose.targets = std::move(targets);
  return pose;
}

inline VelocityGoal velocityGoal(const std::string& body, Vec3 velocity = {}, Vec3 max_difference = {}) {
  VelocityGoal goal;
  goal.body = body;
  goal.velocity = velocity;
  goal.max_difference = max_difference;
  return goal;
}

}  // namespace gac::fitness::testing
