#pragma once
// The thin adapter from what the simulation reports to what the valuation reads.

#include "core/fitness/pose_sample.hpp"
#include "core/sim/sim_frame.hpp"

namespace gac::fitness {

/// Copies `frame`'s time, body positions and velocities, COM and kinetic energies into
/// `sample`, reusing its buffers.
void fillPoseSample(const sim::SimFrame& frame, PoseSample& sample);

}  // namespace gac::fitness
