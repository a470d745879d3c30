#pragma once
// The physical world the character lives in and the simulation's timing.

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/model/vec3.hpp"

namespace gac {

enum class UncontrolledJointMode {
  Hold,     // motor keeps the angle the joint started with (position target and velocity 0)
  Passive,  // no motor: the joint swings freely
};

struct Scene {
  Vec3 gravity{0.0, -9.81, 0.0};
  bool has_ground = true;                    // a static plane at y = 0
  double ground_static_friction = 0.9;
  double ground_dynamic_friction = 0.7;
  double ground_restitution = 0.0;
  double physics_step = 1.0 / 240.0;         // seconds
  double control_interval = 1.0 / 30.0;      // seconds between motor velocity updates
  int solver_iterations = 10;
  double playback_rate = 60.0;               // trajectory frames per second
  double blow_up_speed = 200.0;              // a body faster than this (units/s) blew up
  UncontrolledJointMode uncontrolled_joints = UncontrolledJointMode::Hold;
  // More physics steps (seconds) every genome is also simulated at; its fitness is the mean
  // over physics_step and these, so the evolution prefers motions whose outcome does not hang
  // on one step's chain of contacts (docs/valuation.md, "Robust valuation"). Empty: the thesis'.
  std::vector<double> robust_steps;
  friend bool operator==(const Scene&, const Scene&) = default;
};

/// Longest physics step validation accepts (seconds); longer steps make joints and contacts unstable.
inline constexpr double kMaxPhysicsStep = 0.1;
/// Most robust steps validation accepts (each one more simulation per genome).
inline constexpr std::size_t kMaxRobustSteps = 4;
/// Most solver iterations validation accepts per step.
inline constexpr int kMaxSolverIterations = 1000;

/// Physics steps per control tick: the control interval rounded to whole steps, at least one.
inline int controlSteps(const Scene& scene) {
  return std::max(1, static_cast<int>(std::lround(scene.control_interval / scene.physics_step)));
}

}  // namespace gac
