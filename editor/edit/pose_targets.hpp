#pragma once
// One view over the two kinds of pose goals: a key-pose's targets (Task::key_poses) and
// the final pose, which is the thesis' position goals (Task::body_position_goals, and
// the COM goal). The goal editor drags, toggles and resizes both the same way.

#include <optional>
#include <string>
#include <vector>

#include "core/model/project.hpp"
#include "editor/selection.hpp"

namespace gac::editor {

/// Pointers into one target's fields (valid until the document changes).
struct PoseTarget {
  std::string* body = nullptr;   // empty = centre of mass
  bool* absolute = nullptr;      // position is a place, else a movement from the start
  Vec3* position = nullptr;
  AxisFlags* use = nullptr;
  Vec3* tolerance = nullptr;     // half-sizes of the tolerance box
};

/// Default half-size of a new tolerance box (units).
inline constexpr double kDefaultTolerance = 0.25;

/// Inserts a key-pose at `time` (kept sorted); an existing one at that time is reused. Its index.
std::size_t addKeyPose(Task& task, double time);
/// Where Add key-pose puts a new key-pose with the time cursor at `cursor`: there, unless
/// that is 0 s or earlier (a key-pose must come after the start), then halfway from the
/// start to the first key-pose, or to the end of the animation.
double newKeyPoseTime(const Task& task, double cursor);
/// The time of a pose: a key-pose's, or the end of the animation for the final pose.
double poseTime(const Task& task, const PoseRef& pose);
/// The target of `body` ("" = COM) in `pose`, if it has one.
std::optional<PoseTarget> findPoseTarget(Project& project, const PoseRef& pose, const std::string& body);
/// The target of `body` in `pose`, created at the body's start position if missing.
PoseTarget ensurePoseTarget(Project& project, const PoseRef& pose, const std::string& body);
/// Removes the target of `body` from `pose`; false if it had none.
bool removePoseTarget(Project& project, const PoseRef& pose, const std::string& body);
/// Names of the bodies ("" = COM) that have a target in `pose`.
std::vector<std::string> poseTargetBodies(const Project& project, const PoseRef& pose);
/// Where a body (or the COM, "") starts.
Vec3 startPosition(const Project& project, const std::string& body);
/// Where the target asks `body` to be, in world coordinates.
Vec3 targetWorldPosition(const Project& project, const PoseTarget& target);
/// Moves the target to world position `world` (a movement target stores the difference).
void setTargetWorldPosition(const Project& project, PoseTarget& target, Vec3 world);

}  // namespace gac::editor
