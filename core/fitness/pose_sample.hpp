#pragma once
// The state of the simulated world at one instant, as the valuation sees it. Filled from
// a sim::SimFrame by the animation problem; tests build trajectories by hand.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/vec3.hpp"

namespace gac::fitness {

/// One instant of a simulated animation; per-body vectors are indexed like the model's bodies.
struct PoseSample {
  double time = 0.0;                      // seconds from the start of the animation
  std::vector<Vec3> body_positions;       // world position of each body (units)
  std::vector<Vec3> body_velocities;      // linear velocity of each body (units/s)
  Vec3 com_position;                      // centre of mass of the dynamic bodies (units)
  Vec3 com_velocity;                      // its velocity (units/s)
  std::vector<double> kinetic_energy;     // per body (J); summed with Task::energy_weights
  std::vector<Vec3> body_up_axes;         // world direction of each body's local +Y (fall check)
  std::vector<std::uint8_t> ground_contact;  // per body: touches the ground (fall check)
};

}  // namespace gac::fitness
