#pragma once
// Validation problems tied to the thing they concern, so panels can show each one next
// to its body, joint or goal. Problems carry the model path of the offending value
// ("/structure/bodies/2/mass"); this maps the path back to the element.

#include <optional>
#include <string>
#include <vector>

#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::editor {

enum class ProblemSubject { Body, Hinge, FixedJoint, PositionGoal, VelocityGoal, KeyPose, ComGoal, Task, Evolution, Scene, Other };

struct ProblemPlace {
  ProblemSubject subject = ProblemSubject::Other;
  std::size_t index = 0;  // element index for lists (bodies, hinges, goals, key-poses)
  friend bool operator==(const ProblemPlace&, const ProblemPlace&) = default;
};

/// The element a model path points into.
ProblemPlace placeOfProblem(const std::string& model_path);
/// Validates the document as edited: problems are reported at model paths, not at the
/// file lines the bodies were once read from.
Diagnostics validateForEditor(const Project& project);
/// True when a problem is reported at model path `path` or at a value inside it
/// ("/structure/bodies/2" covers "/structure/bodies/2/mass").
bool hasProblemAt(const Diagnostics& diagnostics, const std::string& path);
/// The worst severity of the problems hasProblemAt finds, if any.
std::optional<Severity> problemSeverityAt(const Diagnostics& diagnostics, const std::string& path);
/// The project with no element remembering the file line it was read from: what the
/// editor validates and runs (its lines are stale after edits, or of a file never written).
Project withoutSources(const Project& project);
/// The errors as the user reads them, without file, line or model path: "joint "Knee":
/// low limit 120 is above high limit 90"; at most `shown`, then "and N more".
std::string describeErrors(const Diagnostics& diagnostics, std::size_t shown = 2);
/// The problems about one element.
std::vector<const Diagnostic*> problemsAbout(const Diagnostics& diagnostics, ProblemSubject subject, std::size_t index);
/// The problems about a whole area (Task, Evolution, Scene, Other: every index).
std::vector<const Diagnostic*> problemsAbout(const Diagnostics& diagnostics, ProblemSubject subject);

}  // namespace gac::editor
