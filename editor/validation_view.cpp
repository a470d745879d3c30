#include "editor/validation_view.hpp"

#include <charconv>
#include <optional>

#include "core/model/validation.hpp"

namespace gac::editor {

namespace {

/// The index after `prefix` + "/" in `path`, if `path` starts so.
std::optional<std::size_t> indexAfter(const std::string& path, const std::string& prefix) {
  if (path.rfind(prefix + "/", 0) != 0) return std::nullopt;
  const char* begin = path.data() + prefix.size() + 1;
  const char* end = path.data() + path.size();
  std::size_t index = 0;
  auto [stop, error] = std::from_chars(begin, end, index);
  if (error != std::errc() || stop == begin) return std::nullopt;
  return index;
}

}  // namespace

ProblemPlace placeOfProblem(const std::string& path) {
  const std::pair<const char*, ProblemSubject> lists[] = {
      {"/structure/bodies", ProblemSubject::Body},
      {"/structure/hinges", ProblemSubject::Hinge},
      {"/structure/fixed_joints", ProblemSubject::FixedJoint},
      {"/task/body_position_goals", ProblemSubject::PositionGoal},
      {"/task/body_velocity_goals", ProblemSubject::VelocityGoal},
      {"/task/key_poses", ProblemSubject::KeyPose},
  };
  for (auto [prefix, subject] : lists)
    if (auto index = indexAfter(path, prefix)) return {subject, *index};
  if (path.rfind("/task/com_", 0) == 0) return {ProblemSubject::ComGoal, 0};
  if (path.rfind("/task", 0) == 0) return {ProblemSubject::Task, 0};
  if (path.rfind("/evolution", 0) == 0) return {ProblemSubject::Evolution, 0};
  if (path.rfind("/scene", 0) == 0) return {ProblemSubject::Scene, 0};
  return {ProblemSubject::Other, 0};
}

std::optional<Severity> problemSeverityAt(const Diagnostics& diagnostics, const std::string& path) {
  std::optional<Severity> worst;
  for (const Diagnostic& diagnostic : diagnostics.items()) {
    const std::string& at = diagnostic.where.element;
    if (at == path || (at.size() > path.size() && at.compare(0, path.size(), path) == 0 && at[path.size()] == '/'))
      if (!worst || diagnostic.severity == Severity::Error) worst = diagnostic.severity;
  }
  return worst;
}

bool hasProblemAt(const Diagnostics& diagnostics, const std::string& path) {
  return problemSeverityAt(diagnostics, path).has_value();
}

std::string describeErrors(const Diagnostics& diagnostics, std::size_t shown) {
  std::string text;
  std::size_t count = 0;
  for (const Diagnostic& diagnostic : diagnostics.items()) {
    if (diagnostic.severity != Severity::Error) continue;
    if (count++ < shown) text += (text.empty() ? "" : "; ") + diagnostic.message;
  }
  if (count > shown) text += "; and " + std::to_string(count - shown) + " more";
  return text;
}

Project withoutSources(const Project& project) {
  Project unsourced = project;
  for (Body& body : unsourced.structure.bodies) body.source = {};
  for (HingeJoint& hinge : unsourced.structure.hinges) hinge.source = {};
  for (FixedJoint& joint : unsourced.structure.fixed_joints) joint.source = {};
  for (PositionGoal& goal : unsourced.task.body_position_goals) goal.source = {};
  for (VelocityGoal& goal : unsourced.task.body_velocity_goals) goal.source = {};
  for (KeyPose& pose : unsourced.task.key_poses) pose.source = {};
  unsourced.task.com_position_goal.source = {};
  unsourced.task.com_velocity_goal.source = {};
  return unsourced;
}

Diagnostics validateForEditor(const Project& project) { return validateProject(withoutSources(project)); }

std::vector<const Diagnostic*> problemsAbout(const Diagnostics& diagnostics, ProblemSubject subject, std::size_t index) {
  std::vector<const Diagnostic*> found;
  for (const Diagnostic& diagnostic : diagnostics.items())
    if (placeOfProblem(diagnostic.where.element) == ProblemPlace{subject, index}) found.push_back(&diagnostic);
  return found;
}

std::vector<const Diagnostic*> problemsAbout(const Diagnostics& diagnostics, ProblemSubject subject) {
  std::vector<const Diagnostic*> found;
  for (const Diagnostic& diagnostic : diagnostics.items())
    if (placeOfProblem(diagnostic.where.element).subject == subject) found.push_back(&diagnostic);
  return found;
}

}  // namespace gac::editor
