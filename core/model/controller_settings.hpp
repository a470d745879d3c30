#pragma once
// How a genome drives the joints (GAC extension; thesis files keep the thesis controller).
//
// Thesis (chapter 3.2): every controlled joint follows its own sinusoid, anchored at the
// start pose, through velocity targets only (core/sim/controller.hpp).
//
// Gait: a periodic pattern every joint shares, closed-loop:
//   theta_d(t) = ramp(t) (offset + a sin(w t + p)) + feedback,   one w for every joint;
//   a mirrored joint (the right of a left/right pair) uses its partner's genes half a cycle
//   later (p + 180 deg), so the gait is symmetric by construction;
//   feedback = sum over the balance signals of gain x signal (torso pitch, its rate, forward
//   speed error, roll, its rate, the COM's offset ahead of the feet, its distance ahead of
//   schedule), the gains genes of their
//   own (a mirrored joint uses its partner's, with the roll terms negated: left and right react
//   oppositely to a sideways lean); with `by_leg`, a leg joint weighs the lean signals by how
//   much its leg stands and the others by how much it swings (core/sim/controller.hpp);
//   ramp(t) eases the pattern in from the start pose over ramp_seconds;
//   the motor's velocity target follows theta_d and closes tracking_gain x (theta_d - theta)
//   per second, so the joint keeps to its pattern under load instead of drifting.

#include <cstddef>
#include <string>
#include <vector>

namespace gac {

enum class ControllerKind { Thesis, Gait };

/// What a balance gain multiplies (radians, rad/s, units/s), read from the balance body;
/// ComOffset: how far (units along +Z) the COM is ahead of the feet on the ground;
/// DistanceError: how far the COM is ahead of where the wanted speed would have taken it;
/// HeightError: how far the body is above its start height (negative when it sinks);
/// Heading: how far (radians) the body's forward axis has turned toward +X;
/// LateralError: how far (units along +X) the COM has drifted to the side of its start.
enum class BalanceSignal {
  Pitch,
  PitchRate,
  SpeedError,
  Roll,
  RollRate,
  ComOffset,
  DistanceError,
  HeightError,
  Heading,
  LateralError
};
inline constexpr std::size_t kBalanceSignalCount = 10;
static_assert(static_cast<std::size_t>(BalanceSignal::LateralError) + 1 == kBalanceSignalCount,
              "kBalanceSignalCount counts every BalanceSignal: the last one is LateralError");

/// Whether a signal is about the side (+X) rather than the front: a mirrored joint feeds it
/// back with its left's gain negated, so the left and right legs answer it in opposite ways
/// (a lean is caught, a turn or drift steered back).
inline bool isSidewaysSignal(BalanceSignal signal) {
  return signal == BalanceSignal::Roll || signal == BalanceSignal::RollRate || signal == BalanceSignal::Heading ||
         signal == BalanceSignal::LateralError;
}

/// Whether a signal is the stance leg's work under `by_leg`: how the body leans (pitch, roll
/// and their rates) and how high it is carried, rather than where the COM goes (speed and
/// distance error, COM offset, heading and lateral error: the swing leg's).
inline bool isStanceSignal(BalanceSignal signal) {
  return signal == BalanceSignal::Pitch || signal == BalanceSignal::PitchRate || signal == BalanceSignal::Roll ||
         signal == BalanceSignal::RollRate || signal == BalanceSignal::HeightError;
}

/// Two joints that move alike half a cycle apart: `right` uses `left`'s genes.
struct MirroredJoints {
  std::string left;
  std::string right;
  friend bool operator==(const MirroredJoints&, const MirroredJoints&) = default;
};

struct BalanceFeedback {
  std::string body;                      // whose pitch and roll are read; empty = no feedback
  std::vector<BalanceSignal> signals{BalanceSignal::Pitch, BalanceSignal::PitchRate, BalanceSignal::SpeedError};
  double max_gain = 2.0;                 // every gain gene maps onto [-max_gain, max_gain]
  double forward_speed = 0.0;            // units/s along +Z the speed error is measured against
  // SIMBICON's split: a leg joint (its lighter side holds one foot) feeds back the lean while
  // its foot is down (the stance hip keeps the torso up) and the COM's speed, distance and
  // offset while it is up (the swing leg places the foot), blended in between by the foot's
  // height (balanceSignalWeight); other joints feed back every signal.
  bool by_leg = false;
  friend bool operator==(const BalanceFeedback&, const BalanceFeedback&) = default;
};

struct ControllerSettings {
  ControllerKind kind = ControllerKind::Thesis;
  double tracking_gain = 10.0;           // gait: 1/s
  double ramp_seconds = 0.5;             // gait: seconds to ease the pattern in
  std::vector<MirroredJoints> mirrored;  // gait only
  BalanceFeedback balance;               // gait only
  friend bool operator==(const ControllerSettings&, const ControllerSettings&) = default;
};

}  // namespace gac
