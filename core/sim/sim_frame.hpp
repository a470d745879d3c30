#pragma once
// One instant of a simulation as the fitness, the editor and the exports see it.

#include <cstdint>
#include <vector>

#include "core/model/vec3.hpp"
#include "core/sim/model.hpp"

namespace gac::sim {

/// The state of every body (Model::bodies order; static bodies included, at rest) and
/// every hinge (Model::hinges order). Buffers are sized once and reused between ticks.
struct SimFrame {
  double time = 0.0;                        // seconds since the start of the evaluation
  std::vector<Vec3> positions;              // world position of each body frame
  std::vector<Quat> orientations;           // world orientation of each body
  std::vector<Vec3> linear_velocities;      // world velocity of each body's centre of mass
  std::vector<Vec3> angular_velocities;     // world angular velocity (rad/s)
  std::vector<double> kinetic_energy;       // J per body (translation + rotation)
  double total_kinetic_energy = 0.0;        // J, every body
  Vec3 com;                                 // centre of mass of Model::com_bodies
  Vec3 com_velocity;
  std::vector<double> joint_angles;         // radians, body1 relative to body0 (0 = initial pose)
  std::vector<double> joint_velocities;     // radians per second
  std::vector<std::uint8_t> ground_contact;  // per body: touches the ground plane

  /// Sizes every buffer for `model`.
  void resize(const Model& model) {
    const std::size_t n = model.bodies.size();
    positions.resize(n);
    orientations.resize(n);
    linear_velocities.resize(n);
    angular_velocities.resize(n);
    kinetic_energy.resize(n);
    joint_angles.resize(model.hinges.size());
    joint_velocities.resize(model.hinges.size());
    ground_contact.resize(n);
  }
};

}  // namespace gac::sim
