#include "core/sim/environment_state.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <set>
#include <utility>

namespace gac::sim {

namespace {

bool finiteAll(const auto& values) {
  return std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); });
}

bool finitePoint(const ContactPointState& p) {
  const double scalars[] = {p.distance,     p.friction,    p.rolling_friction, p.spinning_friction,
                            p.restitution,  p.applied_impulse, p.previous_rhs, p.contact_cfm,
                            p.contact_erp,  p.friction_cfm};
  return finiteAll(p.local_point_a) && finiteAll(p.local_point_b) && finiteAll(p.world_point_a) &&
         finiteAll(p.world_point_b) && finiteAll(p.normal_on_b) && finiteAll(scalars) && finiteAll(p.lateral_impulses) &&
         finiteAll(p.contact_motions) && finiteAll(p.lateral_direction_1) && finiteAll(p.lateral_direction_2);
}

/// Contacts must be between two things of this model that can touch, once per pair.
void checkContacts(const Model& model, const EnvironmentState& state, const std::string& file, Diagnostics& problems) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < state.contacts.size(); ++i) {
    const ContactState& contact = state.contacts[i];
    const SourceRef at{file, 0, "/contacts/" + std::to_string(i)};
    auto indexOf = [&](const std::string& name) -> std::optional<int> {
      if (name.empty()) {
        if (model.scene.has_ground) return -1;
        problems.error(at, "a contact with the ground, but this scene has no ground");
        return std::nullopt;
      }
      const auto body = model.findBody(name);
      if (!body) problems.error(at, "body \"" + name + "\" is not a body of this structure");
      return body;
    };
    const auto a = indexOf(contact.body_a);
    const auto b = indexOf(contact.body_b);
    if (!a || !b) continue;
    const bool a_fixed = *a < 0 || model.bodies[*a].is_static;
    const bool b_fixed = *b < 0 || model.bodies[*b].is_static;
    const std::string names = "\"" + (contact.body_a.empty() ? "(ground)" : contact.body_a) + "\" and \"" +
                              (contact.body_b.empty() ? "(ground)" : contact.body_b) + "\"";
    if (*a == *b || (a_fixed && b_fixed) || (*a >= 0 && *b >= 0 && model.collisionExcluded(*a, *b)))
      problems.error(at, "a contact between " + names + ", which never collide in this structure");
    else if (!pairs.insert({*a, *b}).second)
      problems.error(at, "the contact between " + names + " appears twice");
    if (contact.points.empty() || contact.points.size() > kMaxContactPoints)
      problems.error(at, "a contact has 1 to " + std::to_string(kMaxContactPoints) + " points, this one " +
                             std::to_string(contact.points.size()));
    for (std::size_t p = 0; p < contact.points.size(); ++p)
      if (!finitePoint(contact.points[p]))
        problems.error(SourceRef{file, 0, at.element + "/points/" + std::to_string(p)}, "has a non-finite number");
  }
}

}  // namespace

Diagnostics checkEnvironmentState(const Model& model, const EnvironmentState& state, const std::string& file) {
  Diagnostics problems;
  auto at = [&](const std::string& element) { return SourceRef{file, 0, element}; };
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
    if (!std::isfinite(joint.angle) || !std::isfinite(joint.velocity) || !std::isfinite(joint.hold_angle))
      problems.error(at(element), "joint \"" + joint.name + "\" has a non-finite number");
  }
  for (const ModelHinge& hinge : model.hinges)
    if (!joints_seen.count(hinge.name))
      problems.error(at("/joints"), "joint \"" + hinge.name + "\" of the structure is missing");
  checkContacts(model, state, file, problems);
  return problems;
}

}  // namespace gac::sim
