#pragma once
// The full physical state at one instant (thesis Save_environment_at_last_frame /
// Load_environment), as plain data; core/io/environment_state_file.hpp reads and writes it.
// Values are the simulation's own floats, so saving and loading loses nothing.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/sim/model.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::sim {

struct BodyState {
  std::string name;
  std::array<double, 3> com_position{};       // world position of the centre of mass
  std::array<double, 4> orientation{0, 0, 0, 1};  // world orientation quaternion x, y, z, w
  std::array<double, 3> linear_velocity{};    // world velocity of the centre of mass
  std::array<double, 3> angular_velocity{};   // world, rad/s
  friend bool operator==(const BodyState&, const BodyState&) = default;
};

struct JointState {
  std::string name;
  double angle = 0.0;     // radians, body1 relative to body0, 0 = the structure's pose
  double velocity = 0.0;  // radians per second
  /// Radians: the angle a holding (uncontrolled, "hold") joint keeps, the angle it had when
  /// its animation started; files without it hold `angle`.
  double hold_angle = 0.0;
  friend bool operator==(const JointState&, const JointState&) = default;
};

/// One point of a contact manifold: every field of Bullet's btManifoldPoint that the next
/// step reads (points are refreshed from the local points, warm-started from the impulses,
/// aged by their lifetime, and their friction directions may be reused).
struct ContactPointState {
  std::array<double, 3> local_point_a{};   // in body a's collider frame
  std::array<double, 3> local_point_b{};   // in body b's collider frame
  std::array<double, 3> world_point_a{};   // world, on body a
  std::array<double, 3> world_point_b{};   // world, on body b
  std::array<double, 3> normal_on_b{};     // world, unit, pointing from b towards a
  double distance = 0.0;                   // length units, negative when penetrating
  double friction = 0.0;                   // combined coefficients
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
  double restitution = 0.0;
  int part_a = -1, part_b = -1;            // shape part and child/triangle ids Bullet found
  int index_a = -1, index_b = -1;
  int flags = 0;                           // Bullet's contact point flags
  double applied_impulse = 0.0;            // N s, the warm start of the next step
  double previous_rhs = 0.0;
  std::array<double, 2> lateral_impulses{};  // N s, along the two friction directions
  std::array<double, 2> contact_motions{};
  double contact_cfm = 0.0;                // or combined contact stiffness
  double contact_erp = 0.0;                // or combined contact damping
  double friction_cfm = 0.0;
  int lifetime = 0;                        // physics steps the point has existed
  std::array<double, 3> lateral_direction_1{};  // world, unit
  std::array<double, 3> lateral_direction_2{};
  friend bool operator==(const ContactPointState&, const ContactPointState&) = default;
};

/// One contact manifold between two collision objects, as Bullet orders them.
struct ContactState {
  std::string body_a;  // body name; empty = the ground plane
  std::string body_b;
  std::vector<ContactPointState> points;  // 1 to 4, in Bullet's cache order
  friend bool operator==(const ContactState&, const ContactState&) = default;
};

/// The most points Bullet keeps per manifold (MANIFOLD_CACHE_SIZE).
inline constexpr std::size_t kMaxContactPoints = 4;

/// Every dynamic body and every hinge. Restoring uses each tree's root body and its hinges;
/// the other bodies' entries follow from those and are kept for readers and checks.
struct EnvironmentState {
  double time = 0.0;  // seconds simulated when it was saved
  std::vector<BodyState> bodies;
  std::vector<JointState> joints;
  /// Contact manifolds with points, in the world's canonical order. A state without them
  /// (format version 1) finds its contacts afresh: the same motion, not the same bits.
  std::vector<ContactState> contacts;
  friend bool operator==(const EnvironmentState&, const EnvironmentState&) = default;
};

/// The problems that keep `state` from being a start state of `model` (unknown, duplicate
/// or missing bodies and joints, non-finite numbers, non-unit quaternions, contacts between
/// bodies that cannot touch or with too many points); each names `file` and the entry.
Diagnostics checkEnvironmentState(const Model& model, const EnvironmentState& state, const std::string& file);

}  // namespace gac::sim
