#pragma once
// The thesis' joint controller (chapter 3.2, eq. 3.1-3.3): every controlled joint follows
// theta(t) = a sin(w t + p) + theta0, driven by a velocity motor whose target, set every
// control interval dt, is v = a (sin(w (t + dt) + p) - sin(w t + p)) / dt.
//
// Time: t is the time since the start of the animation, also inside later time steps, so a
// time step's sinusoid is evaluated at the same absolute time as the previous one's end.
//
// Genome layout (fixed, other modules rely on it): genes in [0,1], n = controlled joints x 3
// x time steps, index = (step * controlled_joint_count + joint) * 3 + k with k = 0 amplitude,
// 1 frequency, 2 phase, each mapped linearly into the joint's gene range.

#include <cstddef>
#include <span>
#include <vector>

#include "core/sim/model.hpp"

namespace gac::sim {

/// One joint's sinusoid during one time step, in internal units.
struct Sinusoid {
  double amplitude = 0.0;  // radians
  double frequency = 0.0;  // radians per second
  double phase = 0.0;      // radians
  friend bool operator==(const Sinusoid&, const Sinusoid&) = default;
};

/// Index of gene k (0 amplitude, 1 frequency, 2 phase) of `joint` in `step`.
inline std::size_t geneIndex(std::size_t step, std::size_t joint, std::size_t k, std::size_t controlled_joint_count) {
  return (step * controlled_joint_count + joint) * 3 + k;
}

/// Maps a genome onto sinusoids, [step * controlled_joint_count + joint]; genes outside
/// [0,1] are clamped. Throws std::invalid_argument if the length is not model.genomeLength().
std::vector<Sinusoid> decodeGenome(const Model& model, std::span<const double> genome);

/// Eq. 3.3: the velocity (rad/s) that moves the joint along the sinusoid from t to t + dt.
double motorTargetVelocity(const Sinusoid& sinusoid, double t, double dt);

/// The joint angle change the controller aims at by time t: a (sin(w t + p) - sin(p)).
double sinusoidDisplacement(const Sinusoid& sinusoid, double t);

/// Index of the time step that contains time t (seconds from the start; past the end: the last).
std::size_t timeStepAt(const Model& model, double t);

}  // namespace gac::sim
