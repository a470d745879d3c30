#include "editor/edit/pose_targets.hpp"

#include <algorithm>

#include "editor/edit/structure_edits.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

namespace {

PoseTarget viewOf(KeyPoseTarget& target) {
  return {&target.body, &target.absolute, &target.position, &target.use, &target.tolerance};
}
PoseTarget viewOf(PositionGoal& goal) { return {&goal.body, &goal.absolute, &goal.target, &goal.use, &goal.tolerance}; }

}  // namespace

std::size_t addKeyPose(Task& task, double time) {
  auto& poses = task.key_poses;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (std::abs(poses[i].time - time) < 1e-9) return i;
  auto at = std::find_if(poses.begin(), poses.end(), [&](const KeyPose& pose) { return pose.time > time; });
  KeyPose pose;
  pose.time = time;
  auto inserted = poses.insert(at, pose);
  return static_cast<std::size_t>(inserted - poses.begin());
}

double newKeyPoseTime(const Task& task, double cursor) {
  const double duration = task.duration();
  if (cursor > 0.0) return std::min(cursor, duration);
  return (task.key_poses.empty() ? duration : std::min(task.key_poses.front().time, duration)) * 0.5;
}

double poseTime(const Task& task, const PoseRef& pose) {
  if (pose.kind == PoseRef::Kind::KeyPose && pose.index < task.key_poses.size()) return task.key_poses[pose.index].time;
  if (pose.kind == PoseRef::Kind::Final) return task.duration();
  return 0.0;
}

std::optional<PoseTarget> findPoseTarget(Project& project, const PoseRef& pose, const std::string& body) {
  Task& task = project.task;
  if (pose.kind == PoseRef::Kind::KeyPose && pose.index < task.key_poses.size()) {
    for (KeyPoseTarget& target : task.key_poses[pose.index].targets)
      if (target.body == body) return viewOf(target);
  } else if (pose.kind == PoseRef::Kind::Final) {
    if (body.empty()) {
      if (task.com_position_controlled) return viewOf(task.com_position_goal);
      return std::nullopt;
    }
    for (PositionGoal& goal : task.body_position_goals)
      if (goal.body == body) return viewOf(goal);
  }
  return std::nullopt;
}

PoseTarget ensurePoseTarget(Project& project, const PoseRef& pose, const std::string& body) {
  if (auto found = findPoseTarget(project, pose, body)) return *found;
  Task& task = project.task;
  Vec3 start = startPosition(project, body);
  Vec3 tolerance{kDefaultTolerance, kDefaultTolerance, kDefaultTolerance};
  if (pose.kind == PoseRef::Kind::KeyPose && pose.index < task.key_poses.size()) {
    KeyPoseTarget target;
    target.body = body;
    target.absolute = true;
    target.position = start;
    target.tolerance = tolerance;
    task.key_poses[pose.index].targets.push_back(target);
    return viewOf(task.key_poses[pose.index].targets.back());
  }
  PositionGoal goal;
  goal.body = body;
  goal.absolute = true;
  goal.target = start;
  goal.tolerance = tolerance;
  if (body.empty()) {
    task.com_position_controlled = true;
    task.com_position_goal = goal;
    return viewOf(task.com_position_goal);
  }
  task.body_position_goals.push_back(goal);
  return viewOf(task.body_position_goals.back());
}

bool removePoseTarget(Project& project, const PoseRef& pose, const std::string& body) {
  Task& task = project.task;
  if (pose.kind == PoseRef::Kind::KeyPose && pose.index < task.key_poses.size())
    return std::erase_if(task.key_poses[pose.index].targets, [&](const KeyPoseTarget& t) { return t.body == body; }) > 0;
  if (pose.kind != PoseRef::Kind::Final) return false;
  if (body.empty()) {
    bool had = task.com_position_controlled;
    task.com_position_controlled = false;
    return had;
  }
  return std::erase_if(task.body_position_goals, [&](const PositionGoal& g) { return g.body == body; }) > 0;
}

std::vector<std::string> poseTargetBodies(const Project& project, const PoseRef& pose) {
  std::vector<std::string> bodies;
  const Task& task = project.task;
  if (pose.kind == PoseRef::Kind::KeyPose && pose.index < task.key_poses.size()) {
    for (const KeyPoseTarget& target : task.key_poses[pose.index].targets) bodies.push_back(target.body);
  } else if (pose.kind == PoseRef::Kind::Final) {
    for (const PositionGoal& goal : task.body_position_goals) bodies.push_back(goal.body);
    if (task.com_position_controlled) bodies.push_back("");
  }
  return bodies;
}

Vec3 startPosition(const Project& project, const std::string& body) {
  if (body.empty()) return centreOfMass(project.structure);
  if (auto index = project.structure.findBody(body)) return project.structure.bodies[*index].position;
  return {};
}

Vec3 targetWorldPosition(const Project& project, const PoseTarget& target) {
  if (*target.absolute) return *target.position;
  return startPosition(project, *target.body) + *target.position;
}

void setTargetWorldPosition(const Project& project, PoseTarget& target, Vec3 world) {
  *target.position = *target.absolute ? world : world - startPosition(project, *target.body);
}

}  // namespace gac::editor
