#include "core/fitness/sim_frame_sample.hpp"

namespace gac::fitness {

void fillPoseSample(const sim::SimFrame& frame, PoseSample& sample) {
  sample.time = frame.time;
  sample.body_positions.assign(frame.positions.begin(), frame.positions.end());
  sample.body_velocities.assign(frame.linear_velocities.begin(), frame.linear_velocities.end());
  sample.com_position = frame.com;
  sample.com_velocity = frame.com_velocity;
  sample.kinetic_energy.assign(frame.kinetic_energy.begin(), frame.kinetic_energy.end());
  sample.body_up_axes.resize(frame.orientations.size());
  for (std::size_t b = 0; b < frame.orientations.size(); ++b) {
    const sim::Quat& q = frame.orientations[b];  // q (0, 1, 0) q*, the second column of its matrix
    sample.body_up_axes[b] = {2.0 * (q.x * q.y - q.w * q.z), 1.0 - 2.0 * (q.x * q.x + q.z * q.z),
                              2.0 * (q.y * q.z + q.w * q.x)};
  }
  sample.ground_contact.assign(frame.ground_contact.begin(), frame.ground_contact.end());
}

}  // namespace gac::fitness
