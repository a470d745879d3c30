#include "core/sim/environment_state.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace gac::sim {

Diagnostics checkEnvironmentState(const Model& model, const EnvironmentState& state, const std::string& file) {
  Diagnostics problems;
  auto at = [&](const std::string& element) { return SourceRef{file, 0, element}; };
  auto finiteAll = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  if (!std::isfinite(state.time)) problems.error(at("/time"), "time must be finite");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    const BodyState& body = state.bodies[i];
    const std::string element = "/bodies/" + std::to_string(i);
    const auto index = model.findBody(body.name);
    if (!index) {
      problems.error(at(element), "body \"" + body.name + "\" is not a body of this structure");
      continue;
    }
    if (model.bodies[*index].is_static) {
      problems.error(at(element), "body \"" + body.name + "\" is static in this structure");
      continue;
    }
    if (!seen.insert(body.name).second) problems.error(at(element), "body \"" + body.name + "\" appears twice");
    if (!finiteAll(body.com_position) || !finiteAll(body.orientation) || !finiteAll(body.linear_velocity) ||
        !finiteAll(body.angular_velocity))
      problems.error(at(element), "body \"" + body.name + "\" has a non-finite number");
    const auto& q = body.orientation;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(norm - 1.0) > 1e-3)
      problems.error(at(element), "body \"" + body.name + "\" orientation is not a unit quaternion");
  }
  for (const ModelGroup& group : model.groups)
    for (int b : group.bodies)
      if (!seen.count(model.bodies[b].name))
        problems.error(at("/bodies"), "body \"" + model.bodies[b].name + "\" of the structure is missing");
  std::set<std::string> joints_seen;
  for (std::size_t i = 0; i < state.joints.size(); ++i) {
    const JointState& joint = state.joints[i];
    const std::string element = "/joints/" + std::to_string(i);
    if (!model.findHinge(joint.name)) {
      problems.error(at(element), "joint \"" + joint.name + "\" is not a hinge of this structure");
      continue;
    }
    if (!joints_seen.insert(joint.name).second) problems.error(at(element), "joint \"" + joint.name + "\" appears twice");
    if (!std::isfinite(joint.angle) || !std::isfinite(joint.velocity))
      problems.error(at(element), "joint \"" + joint.name + "\" has a non-finite number");
  }
  for (const ModelHinge& hinge : model.hinges)
    if (!joints_seen.count(hinge.name))
      problems.error(at("/joints"), "joint \"" + hinge.name + "\" of the structure is missing");
  return problems;
}

}  // namespace gac::sim
