#pragma once
// The full physical state at one instant (thesis Save_environment_at_last_frame /
// Load_environment), as plain data; core/io/environment_state_file.hpp reads and writes it.
// Values are the simulation's own floats, so saving and loading loses nothing.

#include <array>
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
  friend bool operator==(const JointState&, const JointState&) = default;
};

/// Every dynamic body and every hinge. Restoring uses each tree's root body and its hinges;
/// the other bodies' entries follow from those and are kept for readers and checks.
struct EnvironmentState {
  double time = 0.0;  // seconds simulated when it was saved
  std::vector<BodyState> bodies;
  std::vector<JointState> joints;
  friend bool operator==(const EnvironmentState&, const EnvironmentState&) = default;
};

/// The problems that keep `state` from being a start state of `model` (unknown, duplicate
/// or missing bodies and joints, non-finite numbers, non-unit quaternions); each names
/// `file` and the offending entry.
Diagnostics checkEnvironmentState(const Model& model, const EnvironmentState& state, const std::string& file);

}  // namespace gac::sim
