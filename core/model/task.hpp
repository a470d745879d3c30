#pragma once
// What the animation must achieve (thesis appendix A.2, Phenotype.xml, and beyond:
// key-poses with tolerance boxes, penalty modes, per-body energy weights).

#include <map>
#include <string>
#include <vector>

#include "core/model/controller_settings.hpp"
#include "core/model/vec3.hpp"
#include "core/util/diagnostics.hpp"

namespace gac {

/// Times closer than this (seconds) are the same instant.
inline constexpr double kSameInstant = 1e-9;

/// A final position goal for one body, or for the centre of mass (body empty),
/// with the thesis' path limits.
struct PositionGoal {
  std::string body;                          // empty = centre of mass
  bool absolute = false;                     // is_the_desired_position: target is a position, else a movement
  Vec3 target;                               // position or displacement from the start
  AxisFlags use;                             // which components count
  Vec3 max_distance;                         // allowed distance from the desired path per axis; 0 = unchecked
  AxisFlags control_only_at_end{false, false, false};
  AxisFlags accurate{true, true, true};      // false: no check during motion, zero error inside max_distance
  Vec3 tolerance;                            // half-sizes of a box around the target with zero error
  SourceRef source;
  friend bool operator==(const PositionGoal& a, const PositionGoal& b) {
    return a.body == b.body && a.absolute == b.absolute && a.target == b.target && a.use == b.use &&
           a.max_distance == b.max_distance && a.control_only_at_end == b.control_only_at_end &&
           a.accurate == b.accurate && a.tolerance == b.tolerance;
  }
};

/// A final velocity goal for one body, or for the centre of mass (body empty).
struct VelocityGoal {
  std::string body;                          // empty = centre of mass
  Vec3 velocity;                             // desired final velocity
  Vec3 max_difference;                       // allowed difference per axis during motion; 0 = unchecked
  SourceRef source;
  friend bool operator==(const VelocityGoal& a, const VelocityGoal& b) {
    return a.body == b.body && a.velocity == b.velocity && a.max_difference == b.max_difference;
  }
};

/// Where one body (or the COM, body empty) should be at a key-pose's time.
struct KeyPoseTarget {
  std::string body;                          // empty = centre of mass
  bool absolute = true;                      // position is absolute, else a movement from the start
  Vec3 position;
  AxisFlags use;
  Vec3 tolerance;                            // half-sizes of the tolerance box; zero error inside
  friend bool operator==(const KeyPoseTarget&, const KeyPoseTarget&) = default;
};

/// A pose the character should pass through at an intermediate time.
struct KeyPose {
  double time = 0.0;                         // seconds from the start
  std::vector<KeyPoseTarget> targets;
  SourceRef source;
  friend bool operator==(const KeyPose& a, const KeyPose& b) { return a.time == b.time && a.targets == b.targets; }
};

/// A body that must stay upright (GAC extension, the walkers' fall check): its local +Y axis
/// within max_tilt_deg of world up and, when min_height > 0, its frame above that height.
/// Checked at every path check, like the path limits.
struct UprightRequirement {
  std::string body;
  double max_tilt_deg = 30.0;
  double min_height = 0.0;                   // units; 0 = unchecked
  SourceRef source;
  friend bool operator==(const UprightRequirement& a, const UprightRequirement& b) {
    return a.body == b.body && a.max_tilt_deg == b.max_tilt_deg && a.min_height == b.min_height;
  }
};

enum class PenaltyMode {
  Abort,     // stop the evaluation; a large value that still ranks by how long it lasted
  Additive,  // add a penalty per violated check and carry on (the thesis' choice)
};

struct Task {
  std::vector<double> time_steps{5.0};       // durations (seconds), each with its own sinusoids
  double standard_distance = 10.0;           // Standardizing_values
  double standard_velocity = 10.0;
  double standard_energy = 100000.0;
  std::vector<std::string> controlled_joints;
  ControllerSettings controller;             // how the genome drives them (GAC extension)

  bool com_position_controlled = false;
  PositionGoal com_position_goal;            // used when com_position_controlled
  std::vector<PositionGoal> body_position_goals;

  bool com_velocity_controlled = false;
  VelocityGoal com_velocity_goal;            // used when com_velocity_controlled
  std::vector<VelocityGoal> body_velocity_goals;

  bool energy_minimised = false;
  std::map<std::string, double> energy_weights;  // body -> weight; bodies not listed weigh 1
  std::vector<std::string> foot_bodies;      // bodies meant to touch the ground; others' ground contacts are counted

  std::vector<KeyPose> key_poses;            // intermediate poses, sorted by time
  PenaltyMode penalty_mode = PenaltyMode::Additive;
  double penalty_check_interval = 0.1;       // seconds between path checks
  double penalty_per_violation = 1.0;        // additive mode: added per violated check

  // The fall check (GAC extension; none in thesis files). A check at which an upright
  // requirement fails, or (only_feet_touch_ground) a body outside foot_bodies touches the
  // ground, is a fall: Abort mode aborts; Additive mode counts it in fall_penalty and, with
  // end_when_fallen, ends the animation there and counts every check left as failed too.
  // Each fallen check adds fall_penalty_per_violation (its own weight: a walker that stands
  // still must not outrank every walker that falls late).
  std::vector<UprightRequirement> upright;
  bool only_feet_touch_ground = false;
  bool end_when_fallen = false;
  double fall_penalty_per_violation = 1.0;

  /// Whether the task has a fall check at all.
  bool checksFalls() const { return !upright.empty() || only_feet_touch_ground; }

  /// Total animation length: the sum of the time steps (seconds).
  double duration() const;
  /// Genome length (core/model/genome_layout.hpp): controlled joints x 3 x time steps for
  /// the thesis controller.
  std::size_t genomeLength() const;
  friend bool operator==(const Task& a, const Task& b) {
    return a.time_steps == b.time_steps && a.standard_distance == b.standard_distance &&
           a.standard_velocity == b.standard_velocity && a.standard_energy == b.standard_energy &&
           a.controlled_joints == b.controlled_joints && a.controller == b.controller && a.com_position_controlled == b.com_position_controlled &&
           a.com_position_goal == b.com_position_goal && a.body_position_goals == b.body_position_goals &&
           a.com_velocity_controlled == b.com_velocity_controlled && a.com_velocity_goal == b.com_velocity_goal &&
           a.body_velocity_goals == b.body_velocity_goals && a.energy_minimised == b.energy_minimised &&
           a.energy_weights == b.energy_weights && a.foot_bodies == b.foot_bodies && a.key_poses == b.key_poses && a.penalty_mode == b.penalty_mode &&
           a.penalty_check_interval == b.penalty_check_interval && a.penalty_per_violation == b.penalty_per_violation &&
           a.upright == b.upright && a.only_feet_touch_ground == b.only_feet_touch_ground &&
           a.end_when_fallen == b.end_when_fallen && a.fall_penalty_per_violation == b.fall_penalty_per_violation;
  }
};

}  // namespace gac
