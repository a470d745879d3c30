#pragma once
// One evaluation: reset the world, drive the controlled joints with the genome's sinusoids
// and report what happened. Pure: same model, genome, start state and options give the same
// bits, on any thread, in any process.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/sim/model.hpp"
#include "core/sim/sim_frame.hpp"
#include "core/sim/sim_state.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::sim {

/// Watches an evaluation; called at t = 0 and after every control interval.
class SimObserver {
 public:
  virtual ~SimObserver() = default;
  /// Sees the current frame (valid only during the call); return false to stop early.
  virtual bool onControlTick(const SimFrame& frame) = 0;
};

struct SimOptions {
  std::optional<double> seconds;       // how long to simulate; default: the task's duration
  bool record_trajectory = false;
  std::optional<double> playback_rate;  // frames per second; default: the scene's playback rate
  /// The animation time (seconds, rounded to whole physics steps) at which the controller's
  /// clock starts: 0 starts the animation anew; a loaded state's time continues its animation.
  double clock_start = 0.0;
};

struct SimResult {
  SimFrame final_frame;                      // the last frame without a blow-up
  std::optional<Trajectory> trajectory;      // when SimOptions::record_trajectory
  double max_joint_limit_violation_deg = 0.0;  // largest excursion past a hinge limit
  bool blew_up = false;                      // NaN, or a body faster than Scene::blow_up_speed
  std::string blow_up_reason;                // which body, when, why
  bool stopped_early = false;                // the observer asked to stop
  int non_foot_ground_contacts = 0;          // control ticks at which a non-foot body touched the ground
  std::int64_t steps = 0;                    // physics steps taken
};

/// Resets `state` and simulates `genome` (Model::genomeLength() genes in [0,1]; throws
/// std::invalid_argument otherwise) for the task's duration or `options.seconds`.
SimResult simulate(const Model& model, std::span<const double> genome, SimState& state, const SimOptions& options = {},
                   SimObserver* observer = nullptr);

/// Why `frame` counts as a blow-up (non-finite number, or a body faster than the scene's
/// blow-up speed), or an empty string if it does not.
std::string findBlowUp(const Model& model, const SimFrame& frame);

}  // namespace gac::sim
