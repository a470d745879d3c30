#pragma once
// Structure debug (thesis appendix B): the character simulated with its motors under the
// user's hand, to check a new character before evolving it. One physics world, stepped
// on the UI thread (a few physics steps per frame, well under a millisecond).

#include <memory>
#include <string>
#include <vector>

#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/sim_frame.hpp"
#include "core/sim/sim_state.hpp"
#include "editor/debug/real_time_steps.hpp"
#include "editor/viewport/render_list_builder.hpp"

namespace gac::editor {

class StructureDebugSession {
 public:
  /// Motor velocity change per press of 3 / 4 (rad/s).
  static constexpr double kVelocityStep = 0.5;

  /// Compiles `project` and builds its world; nothing (with `error`) if it does not compile.
  static std::unique_ptr<StructureDebugSession> start(const Project& project, std::string& error);

  /// Advances the simulation by `seconds` of real time.
  void advance(double seconds);
  /// F5: every motor off (limp) or back on, holding still.
  void toggleRagdoll();
  bool ragdoll() const { return sim_->ragdoll(); }
  /// 1 / 2: the previous / next hinge becomes the controlled one.
  void selectJoint(int step);
  /// Hinge `index` (Structure::hinges order) becomes the controlled one; false if there is none such.
  bool setCurrentJoint(int index);
  /// 3 / 4: faster / slower by kVelocityStep; 5: zero.
  void changeVelocity(double delta);
  void zeroVelocity();
  /// Back to the start state (the structure's pose, or the loaded environment).
  void reset();
  /// F4: writes the current state to `path`; false with `error` on failure.
  bool saveEnvironment(const std::string& path, std::string& error);
  /// F3: makes the state in `path` the start state and resets to it; false with `error`.
  bool loadEnvironment(const std::string& path, std::string& error);

  /// Where each body is now (Structure::bodies order).
  std::vector<BodyPlacement> placements() const;
  int currentJoint() const { return current_joint_; }
  /// Name of the controlled joint ("" when the character has no hinge).
  std::string currentJointName() const;
  double currentVelocity() const { return velocities_.empty() ? 0.0 : velocities_[current_joint_]; }
  /// Angle of every hinge (radians) and the simulated time.
  const std::vector<double>& jointAngles() const { return frame_.joint_angles; }
  double time() const { return sim_->time(); }
  /// The document the world was built from.
  const Project& project() const { return project_; }

 private:
  StructureDebugSession(Project project, std::unique_ptr<sim::Model> model);
  void applyVelocity();

  Project project_;
  std::unique_ptr<sim::Model> model_;  // the world refers to it: it lives as long as the session
  std::unique_ptr<sim::SimState> sim_;
  RealTimeSteps real_time_;            // the editor's frames as whole physics steps
  sim::SimFrame frame_;
  std::vector<double> velocities_;     // target per hinge (rad/s)
  int current_joint_ = 0;
};

}  // namespace gac::editor
