#pragma once
// Tiny projects written inline for the simulation tests, and an observer they share.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/model/project.hpp"
#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"

namespace gac::sim::test {

/// The compiled model of a project the test expects to compile.
inline Model compiled(const Project& project) {
  auto result = compile(project);
  EXPECT_TRUE(result.ok()) << result.diagnostics().toString();
  return std::move(result).value();
}

inline Body box(std::string name, Vec3 position, Vec3 half_extents, double mass) {
  Body body;
  body.name = std::move(name);
  body.position = position;
  body.half_extents = half_extents;
  body.mass = mass;
  return body;
}

inline HingeJoint hinge(std::string name, std::string body0, std::string body1, Vec3 anchor, Vec3 axis,
                        double max_force = 100.0) {
  HingeJoint joint;
  joint.name = std::move(name);
  joint.body0 = std::move(body0);
  joint.body1 = std::move(body1);
  joint.anchor = anchor;
  joint.axis = axis;
  joint.max_force = max_force;
  return joint;
}

/// Two boxes side by side along x, joined by a hinge about +z at the origin; no gravity, no
/// ground. `left_first` false lists the right body first (which makes it the root).
inline Project twoBodyHinge(bool left_first = true, double left_mass = 1.0, double right_mass = 1.0) {
  Project project;
  project.scene.gravity = {0, 0, 0};
  project.scene.has_ground = false;
  Body left = box("left", {-1.0, 2.0, 0.0}, {0.9, 0.2, 0.2}, left_mass);
  Body right = box("right", {1.0, 2.0, 0.0}, {0.9, 0.2, 0.2}, right_mass);
  if (left_first) project.structure.bodies = {left, right};
  else project.structure.bodies = {right, left};
  project.structure.hinges = {hinge("middle", "left", "right", {0.0, 2.0, 0.0}, {0, 0, 1}, 50.0)};
  project.task.controlled_joints = {"middle"};
  project.task.time_steps = {2.0};
  return project;
}

/// A torso on two legs (hip and knee hinges each, feet welded on) standing on the ground.
inline Project walker() {
  Project project;
  auto& s = project.structure;
  s.bodies.push_back(box("torso", {0.0, 2.6, 0.0}, {0.5, 0.6, 0.25}, 10.0));
  for (const char* side : {"left", "right"}) {
    const double x = std::string(side) == "left" ? -0.3 : 0.3;
    const std::string p = side;
    s.bodies.push_back(box(p + "_thigh", {x, 1.5, 0.0}, {0.12, 0.45, 0.12}, 3.0));
    s.bodies.push_back(box(p + "_shin", {x, 0.55, 0.0}, {0.1, 0.45, 0.1}, 2.0));
    Body foot = box(p + "_foot", {x, 0.05, 0.1}, {0.12, 0.05, 0.25}, 1.0);
    s.bodies.push_back(foot);
    HingeJoint hip = hinge(p + "_hip", "torso", p + "_thigh", {x, 1.95, 0.0}, {1, 0, 0}, 150.0);
    hip.limit_low_deg = -60;
    hip.limit_high_deg = 60;
    HingeJoint knee = hinge(p + "_knee", p + "_thigh", p + "_shin", {x, 1.02, 0.0}, {1, 0, 0}, 100.0);
    knee.limit_low_deg = -5;
    knee.limit_high_deg = 120;
    s.hinges.push_back(hip);
    s.hinges.push_back(knee);
    FixedJoint ankle;
    ankle.body0 = p + "_shin";
    ankle.body1 = p + "_foot";
    s.fixed_joints.push_back(ankle);
    project.task.controlled_joints.push_back(p + "_hip");
    project.task.controlled_joints.push_back(p + "_knee");
    project.task.foot_bodies.push_back(p + "_foot");
  }
  project.task.time_steps = {1.0, 1.0};
  return project;
}

/// Records the first hinge's angle at every control tick.
struct AngleRecorder : SimObserver {
  bool onControlTick(const SimFrame& frame) override {
    times.push_back(frame.time);
    angles.push_back(frame.joint_angles[0]);
    return true;
  }
  std::vector<double> times;
  std::vector<double> angles;
};

}  // namespace gac::sim::test
