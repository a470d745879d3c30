#pragma once
// A Task compiled for fast valuation: body names resolved to indices, key-poses merged
// into targets and desired paths, term names fixed. Immutable, shared by all workers.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/model/task.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::fitness {

/// Stands for "the centre of mass" where a body index is expected.
inline constexpr std::size_t kCentreOfMass = std::numeric_limits<std::size_t>::max();

/// Somewhere a body (or the COM) should be at a given time, within a tolerance box.
struct PositionTarget {
  std::size_t body = kCentreOfMass;
  std::string term_name;        // "position:NAME", "keypose[i]@T:NAME"
  double time = 0.0;            // seconds; final targets at the animation's end
  bool is_final = false;        // counts for final_error_percent
  bool absolute = false;        // target is a world position, else a movement from the start
  Vec3 target;                  // units
  AxisFlags use;
  Vec3 tolerance;               // half-sizes of the zero-error box (units)
};

/// One axis of a path limit: a point on the desired path, absolute or relative to the start.
struct LimitWaypoint {
  double time = 0.0;            // seconds
  bool absolute = false;
  double value = 0.0;           // units
};

/// Max_distance_accepted of one position goal, with its desired path's waypoints per axis.
struct PathLimit {
  std::size_t body = kCentreOfMass;
  Vec3 max_distance;                                   // units; 0 = unchecked
  AxisFlags during_motion{false, false, false};        // checked every penalty interval
  AxisFlags at_end{false, false, false};               // checked once at the end only
  std::vector<LimitWaypoint> waypoints[3];             // excluding the start (added per run)
};

/// A final velocity goal and its Max_velocity_difference_accepted.
struct VelocityTarget {
  std::size_t body = kCentreOfMass;
  std::string term_name;        // "velocity:NAME"
  Vec3 velocity;                // desired final velocity (units/s)
  Vec3 max_difference;          // per axis, around the desired velocity path; 0 = unchecked
};

/// An upright requirement with its body resolved: up_y is the cosine of the largest tilt.
struct UprightCheck {
  std::size_t body = 0;
  double min_up_y = 0.0;        // the body's up axis' world y must stay at or above this
  double min_height = 0.0;      // units; 0 = unchecked
};

/// Everything one valuation needs, derived once from a Task.
struct ValuationPlan {
  /// Compiles `task` against the bodies of the simulated world, in the order a PoseSample
  /// lists them. The task's values must have passed validateProject (core/model/validation,
  /// where every rule about them lives); the only failure left is a body name the world lacks.
  static Result<ValuationPlan> compile(const Task& task, const std::vector<std::string>& body_names);

  std::vector<std::string> term_names;          // one per term a valuation returns, in order
  double duration = 0.0;                        // seconds
  std::size_t body_count = 0;
  std::vector<PositionTarget> targets;          // final goals first, then key-pose targets by time
  std::vector<PathLimit> path_limits;
  std::vector<VelocityTarget> velocity_targets;
  std::vector<double> energy_weights;           // per body
  bool energy_minimised = false;
  double standard_distance = 1.0;               // units
  double standard_velocity = 1.0;               // units/s
  double standard_energy = 1.0;                 // J s
  PenaltyMode penalty_mode = PenaltyMode::Additive;
  double penalty_check_interval = 0.1;          // seconds
  double penalty_per_violation = 1.0;
  std::vector<UprightCheck> upright;            // the fall check (Task::upright)
  std::vector<std::uint8_t> may_touch_ground;   // per body when only feet may touch; else empty
  bool end_when_fallen = false;
  double fall_penalty_per_violation = 1.0;
  // Indices of the fixed terms in term_names (velocity_penalty/energy only when present).
  std::size_t path_penalty_term = 0;
  std::optional<std::size_t> velocity_penalty_term;
  std::optional<std::size_t> fall_penalty_term;  // when the task checks falls
  std::optional<std::size_t> energy_term;
  std::size_t blow_up_term = 0;
};

}  // namespace gac::fitness
