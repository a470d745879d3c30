#pragma once
// The joint controllers (core/model/controller_settings.hpp says what each does).
//
// Thesis (chapter 3.2, eq. 3.1-3.3): every controlled joint follows
// theta(t) = a sin(w t + p) + theta0, driven by a velocity motor whose target, set every
// control interval dt, is v = a (sin(w (t + dt) + p) - sin(w t + p)) / dt.
// Time: t is the time since the start of the animation, also inside later time steps, so a
// time step's sinusoid is evaluated at the same absolute time as the previous one's end.
//
// Gait: theta_d(t) = ramp(t) (offset + a sin(w t + p)) + feedback, tracked in closed loop.
//
// Genome layout: core/model/genome_layout.hpp (Model::layout); genes in [0,1], each mapped
// linearly into its range.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/sim/model.hpp"
#include "core/sim/sim_frame.hpp"

namespace gac::sim {

/// One joint's sinusoid during one time step, in internal units.
struct Sinusoid {
  double amplitude = 0.0;  // radians
  double frequency = 0.0;  // radians per second
  double phase = 0.0;      // radians (a mirrored joint's includes its half cycle)
  double offset = 0.0;     // radians; gait only (the thesis' sine is anchored at the start angle)
  friend bool operator==(const Sinusoid&, const Sinusoid&) = default;
};

/// A genome in real units: what every controlled joint does.
struct JointPatterns {
  std::vector<Sinusoid> sinusoids;  // [step * controlled joints + joint]
  std::vector<double> gains;        // gait: [joint * signals + signal] (mirrored: roll terms negated)
};

/// Index of gene k (0 amplitude, 1 frequency, 2 phase) of `joint` in `step`, thesis layout.
inline std::size_t geneIndex(std::size_t step, std::size_t joint, std::size_t k, std::size_t controlled_joint_count) {
  return (step * controlled_joint_count + joint) * 3 + k;
}

/// Maps a genome onto every joint's pattern; genes outside [0,1] are clamped. Throws
/// std::invalid_argument if the length is not model.genomeLength().
JointPatterns decodeGenome(const Model& model, std::span<const double> genome);

/// Eq. 3.3: the velocity (rad/s) that moves the joint along the sinusoid from t to t + dt.
double motorTargetVelocity(const Sinusoid& sinusoid, double t, double dt);

/// The joint angle change the thesis controller aims at by time t: a (sin(w t + p) - sin(p)).
double sinusoidDisplacement(const Sinusoid& sinusoid, double t);

/// The gait controller's pattern at time t, before feedback: ramp(t) (offset + a sin(w t + p)).
double gaitPatternAngle(const Sinusoid& sinusoid, double t, double ramp_seconds);

using BalanceSignals = std::array<double, kBalanceSignalCount>;

/// The balance signals (BalanceSignal order) of `body` in `frame`: pitch (rad, forward lean
/// toward +Z positive), its rate, the COM's speed along +Z minus `forward_speed`, roll (rad,
/// lean toward +X, the character's left, positive), its rate, the COM's distance along +Z
/// ahead of the mean position of the feet on the ground (0 when none is), its distance
/// along +Z ahead of its start moved on at `forward_speed` for the frame's time, and the
/// body's height above its start height.
BalanceSignals balanceSignals(const Model& model, const SimFrame& frame, int body, double forward_speed);

/// How much a gait joint's gain for `signal` acts now, in [0, 1]: fully, unless the feedback
/// is split by leg and the joint has a foot below it (Model::leg_foot). Then the leg stands
/// by 1 - (the foot's rise above its start height) / (its full height, or diameter), clamped,
/// and a stance signal (isStanceSignal) acts by that much, the others by the rest. A smooth
/// measure, not the contact flag: switching on contact made outcomes depend on the step, and
/// so did a band of half the foot's height (docs/results.md, the fidelity check).
double balanceSignalWeight(const Model& model, std::size_t joint, BalanceSignal signal, const SimFrame& frame);

/// Index of the time step that contains time t (seconds from the start; past the end: the last).
std::size_t timeStepAt(const Model& model, double t);

}  // namespace gac::sim
