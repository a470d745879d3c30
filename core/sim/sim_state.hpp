#pragma once
// One worker's physics world (the third data tier): a Bullet multibody world built from a
// Model. Never shared between threads. reset() rebuilds the world from scratch at the start
// state, so an evaluation gives the same bits in a fresh or a reused SimState, in any thread
// or process (see docs/simulation.md).

#include <cstdint>
#include <memory>
#include <string>

#include "core/sim/environment_state.hpp"
#include "core/sim/model.hpp"
#include "core/sim/sim_frame.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::sim {

struct BulletWorld;

class SimState {
 public:
  /// Builds the world of `model` (which must outlive this) at its initial pose.
  explicit SimState(const Model& model);
  ~SimState();
  SimState(const SimState&) = delete;
  SimState& operator=(const SimState&) = delete;

  const Model& model() const { return model_; }

  /// Rebuilds the world at the start state: the model's initial pose, or the loaded state.
  void reset();
  /// Makes `state` the start state of this and every later reset(); on errors keeps the old one.
  Diagnostics setStartState(const EnvironmentState& state, const std::string& file);
  /// Goes back to the model's initial pose as start state (and resets).
  void clearStartState();
  bool hasStartState() const;

  /// Advances one physics step (Model::scene.physics_step seconds).
  void step();
  std::int64_t stepCount() const;
  /// Seconds since the last reset: stepCount() x physics step.
  double time() const;

  /// Sets a hinge motor's target velocity (rad/s) without changing its force.
  void setMotorTarget(int hinge, double velocity);
  double jointAngle(int hinge) const;     // radians, body1 relative to body0
  double jointVelocity(int hinge) const;  // radians per second
  /// Largest joint-limit violation (radians) seen after any physics step since reset().
  double maxJointLimitViolation() const;

  // Structure debugging (thesis appendix B).
  /// Switches the hinge's motor on at its max force with this target velocity (rad/s).
  void setMotorVelocity(int hinge, double velocity);
  /// true: every motor off (the character goes limp); false: motors back on (velocity 0, or holding their hold angle).
  void setRagdoll(bool ragdoll);
  bool ragdoll() const;

  /// Writes the current state of every body and hinge into `frame` (sized on first use).
  void fillFrame(SimFrame& frame) const;
  /// The full current state, exactly (what an environment state file stores).
  EnvironmentState captureState() const;
  /// A 64-bit FNV-1a hash of the exact bits of every position, orientation and velocity, and the time.
  std::uint64_t stateHash() const;

 private:
  const Model& model_;
  std::unique_ptr<BulletWorld> world_;
};

}  // namespace gac::sim
