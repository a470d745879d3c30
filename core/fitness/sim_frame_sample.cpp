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
  for (std::size_t b = 0; b < frame.orientations.size(); ++b) sample.body_up_axes[b] = upAxis(frame.orientations[b]);
  sample.ground_contact.assign(frame.ground_contact.begin(), frame.ground_contact.end());
}

}  // namespace gac::fitness
