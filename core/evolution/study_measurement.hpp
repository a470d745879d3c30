#pragma once
// `gac study`'s look at one genome: simulated once more with its trajectory, how close it
// gets (final error) and whether it walks upright (docs/study.md).

#include <optional>
#include <span>
#include <string>

#include "core/fitness/animation_problem.hpp"

namespace gac::evolution {

/// The criteria of docs/study.md.
inline constexpr double kSuccessErrorPercent = 1.0;      // success: final error below this
inline constexpr double kCloseErrorPercent = 5.0;        // also tracked: below this
inline constexpr double kUprightMaxTiltDeg = 30.0;       // walks upright: worst tilt at most this
inline constexpr double kJointLimitToleranceDeg = 2.0;   // walks upright: limits kept within this

struct GenomeMeasurement {
  std::optional<double> final_error_percent;     // none when the task has no final target
  int non_foot_ground_contacts = 0;              // control ticks with a non-foot body on the ground
  double max_joint_limit_violation_deg = 0.0;
  bool blew_up = false;
  std::optional<std::string> upright_body;       // none: upright is not applicable
  std::optional<double> worst_tilt_deg;          // of the upright body over the trajectory; NaN on a blow-up
  std::optional<bool> walks_upright;             // none when upright is not applicable
  bool success = false;
};

/// Simulates `genome` once (AnimationProblem::evaluate, trajectory recorded) and measures it.
GenomeMeasurement measureGenome(const fitness::AnimationProblem& problem, std::span<const double> genome);

/// No non-foot ground contact, worst tilt <= kUprightMaxTiltDeg, joint limits kept within
/// kJointLimitToleranceDeg, no blow-up.
bool walksUpright(int non_foot_ground_contacts, double worst_tilt_deg, double max_joint_limit_violation_deg,
                  bool blew_up);

/// Final error below kSuccessErrorPercent and walks upright; when upright is not applicable,
/// final error below kSuccessErrorPercent and no blow-up.
bool isSuccess(const std::optional<double>& final_error_percent, const std::optional<bool>& walks_upright,
               bool blew_up);

}  // namespace gac::evolution
