#pragma once
// The thesis' valuation of one animation (sections 3.3.4, 5.2, appendix A.2), fed one
// PoseSample at a time while the simulation runs so that Abort mode can stop it early.
//
// Terms (each one part of the fitness; fitness is their sum, minimised):
//  - position/key-pose targets: |distance outside the tolerance box over the used axes|
//    / standard_distance, at the target's time (key-poses interpolated between samples);
//  - velocity goals: |final velocity - desired| / standard_velocity;
//  - path_penalty / velocity_penalty: Additive mode adds penalty_per_violation for every
//    check (every penalty_check_interval, and once at the end) at which some limit is
//    exceeded; Abort mode stops at the first violation and scores
//    kAbortPenalty + (1 - survived fraction) * kAbortPenalty;
//  - fall_penalty (tasks with a fall check): Additive mode adds fall_penalty_per_violation for
//    every check at which the character has fallen (an upright requirement fails, or a body
//    that is not a foot touches the ground); with end_when_fallen the first fall ends the
//    animation and every check left counts as fallen too (a fallen character stays down), so
//    the ranking is the one a full run would give, for a fraction of the physics; the goal
//    terms are then measured where it fell. Abort mode aborts at the first fall;
//  - energy: integral over time of the weighted kinetic energy (J s) / standard_energy;
//  - blow_up: kBlowUpFitness when the physics blew up or a value went non-finite (all
//    other terms are then 0), so the fitness is always finite.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/fitness/desired_path.hpp"
#include "core/fitness/pose_sample.hpp"
#include "core/fitness/valuation_plan.hpp"

namespace gac::fitness {

/// The fitness of an individual whose physics blew up: the worst value any evaluation gets.
inline constexpr double kBlowUpFitness = 1e9;
/// Abort mode: an aborted animation scores this plus this times the unsurvived fraction.
inline constexpr double kAbortPenalty = 1e6;

/// The outcome of valuing one animation.
struct Valuation {
  double fitness = 0.0;                       // sum of terms (minimised)
  std::vector<double> terms;                  // in ValuationPlan::term_names order
  std::optional<double> final_error_percent;  // see finalErrorPercent(); none without final targets
  bool blew_up = false;
  bool aborted = false;                       // Abort mode stopped the animation
  double end_time = 0.0;                      // seconds reached
  int path_violations = 0;                    // checks with a position limit exceeded
  int velocity_violations = 0;                // checks with a velocity limit exceeded
  int fall_violations = 0;                    // checks at which the character had fallen (or would have)
  std::optional<double> fell_at;              // seconds: the first check that found it fallen
};

/// Values one animation, sample by sample; one object per evaluation (cheap to make).
class ValuationRun {
 public:
  explicit ValuationRun(const ValuationPlan& plan);

  /// Takes the next sample (the first is the start state, t = 0); false means Abort mode
  /// wants the simulation stopped.
  bool observe(const PoseSample& sample);
  /// Finishes with the last state reached (observed first when newer than the last sample).
  Valuation finish(const PoseSample& last, bool blew_up);

 private:
  void start(const PoseSample& sample);
  void sampleKeyPoses(const PoseSample& previous, const PoseSample& current);
  void integrateEnergy(const PoseSample& previous, const PoseSample& current);
  bool checkLimits(const PoseSample& sample, bool at_end);
  bool positionLimitsExceeded(const PoseSample& sample, bool regular_axes, bool end_axes) const;
  bool velocityLimitsExceeded(const PoseSample& sample, bool regular_axes) const;
  bool fallen(const PoseSample& sample) const;
  int checksAfter(double time) const;
  void abort(double time, std::size_t term);

  const ValuationPlan& plan_;
  std::optional<PoseSample> previous_;
  PoseSample start_;
  std::vector<DesiredPath> paths_;            // per path limit
  std::vector<std::optional<Vec3>> reached_;  // per target: position at its time, once reached
  double next_check_time_ = 0.0;
  double last_check_time_ = -1.0;
  double energy_ = 0.0;                       // J s
  bool non_finite_ = false;
  bool ended_ = false;                        // end_when_fallen stopped the animation
  Valuation result_;
};

/// Values a whole recorded trajectory (samples in time order, the first at t = 0).
Valuation valueTrajectory(const ValuationPlan& plan, const std::vector<PoseSample>& samples, bool blew_up = false);

/// The final error as a percentage of the distance to cover, over the final targets
/// (position goals and key-poses at the end): 100 * sum |error outside the tolerance box|
/// / sum |displacement the target asks for from the start|, both over the used axes; when
/// every target asks to stay put, the denominator is the standardising distance.
std::optional<double> finalErrorPercent(const ValuationPlan& plan, const PoseSample& start, const PoseSample& last);

}  // namespace gac::fitness
