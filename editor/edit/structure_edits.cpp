#include "editor/edit/structure_edits.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string_view>

#include "core/model/start_overlap.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

namespace {

/// Colours new bodies take in turn: distinct, mid-bright, readable on the dark ground.
const Colour kPalette[] = {{0.30f, 0.55f, 0.85f}, {0.90f, 0.55f, 0.20f}, {0.35f, 0.70f, 0.40f},
                           {0.80f, 0.35f, 0.40f}, {0.65f, 0.50f, 0.80f}, {0.85f, 0.78f, 0.30f}};

bool nameTaken(const Structure& structure, const std::string& name) {
  auto same = [&](const auto& item) { return item.name == name; };
  return std::any_of(structure.bodies.begin(), structure.bodies.end(), same) ||
         std::any_of(structure.hinges.begin(), structure.hinges.end(), same) ||
         std::any_of(structure.fixed_joints.begin(), structure.fixed_joints.end(), same);
}

/// Half the size of a body along the x axis of the world (its bounding box, rotation included).
double halfWidthX(const Body& body) { return halfExtentAlong(placedShape(body), {1.0, 0.0, 0.0}); }

bool jointExists(const Structure& structure, const std::string& a, const std::string& b) {
  auto joins = [&](const auto& joint) {
    return (joint.body0 == a && joint.body1 == b) || (joint.body0 == b && joint.body1 == a);
  };
  return std::any_of(structure.hinges.begin(), structure.hinges.end(), joins) ||
         std::any_of(structure.fixed_joints.begin(), structure.fixed_joints.end(), joins);
}

bool checkJoinable(const Structure& structure, std::size_t body0, std::size_t body1, std::string& error) {
  if (body0 >= structure.bodies.size() || body1 >= structure.bodies.size()) {
    error = "select two bodies to join";
    return false;
  }
  if (body0 == body1) {
    error = "a joint needs two different bodies";
    return false;
  }
  if (jointExists(structure, structure.bodies[body0].name, structure.bodies[body1].name)) {
    error = "\"" + structure.bodies[body0].name + "\" and \"" + structure.bodies[body1].name + "\" are already joined";
    return false;
  }
  return true;
}

/// Reflection through x = 0 of a rotation: the axis is a pseudovector, (x, -y, -z).
AngleAxis mirroredRotation(const AngleAxis& rotation) {
  if (rotation.angle_deg == 0.0) return rotation;  // no turn: the axis means nothing, keep it as it reads
  return {rotation.angle_deg, {rotation.axis.x, 0.0 - rotation.axis.y, 0.0 - rotation.axis.z}};
}
/// Through x = 0; `0.0 - x` rather than `-x` so that 0 stays 0, not -0 (shown as "-0.000").
Vec3 mirroredPoint(Vec3 p) { return {0.0 - p.x, p.y, p.z}; }

/// Swaps every Left/Right (as Left, left or LEFT) for the other; false when there is none.
bool swapSideWords(std::string& name) {
  static const std::pair<const char*, const char*> kWords[] = {{"Left", "Right"}, {"left", "right"}, {"LEFT", "RIGHT"},
                                                               {"Right", "Left"}, {"right", "left"}, {"RIGHT", "LEFT"}};
  std::string out;
  bool swapped = false;
  for (std::size_t i = 0; i < name.size();) {
    bool matched = false;
    for (auto [from, to] : kWords) {
      std::string_view word(from);
      if (name.compare(i, word.size(), word) == 0) {
        out += to;
        i += word.size();
        matched = swapped = true;
        break;
      }
    }
    if (!matched) out += name[i++];
  }
  if (swapped) name = out;
  return swapped;
}

/// What a map keeps under a renamed element's `old_name` goes under `name`.
template <typename Map>
void renameKey(Map& map, const std::string& old_name, const std::string& name) {
  if (auto entry = map.extract(old_name)) {
    entry.key() = name;
    map.insert(std::move(entry));
  }
}

}  // namespace

std::string uniqueName(const Structure& structure, const std::string& base) {
  for (int number = 1;; ++number) {
    std::string name = base + std::to_string(number);
    if (!nameTaken(structure, name)) return name;
  }
}

std::size_t addBody(Project& project, BodyShape shape, std::optional<std::size_t> next_to) {
  Structure& structure = project.structure;
  Body body;
  body.shape = shape;
  body.name = uniqueName(structure, shape == BodyShape::Box ? "Box" : "Sphere");
  body.material = shape == BodyShape::Box ? "cube" : "sphere";
  body.colour = kPalette[structure.bodies.size() % std::size(kPalette)];
  const double half_width = halfWidthX(body);
  // On the ground, beside the neighbour (or the rightmost body), at its depth.
  body.position = {0.0, -bottomOf(body), 0.0};
  if (next_to && *next_to < structure.bodies.size()) {
    const Body& neighbour = structure.bodies[*next_to];
    body.position.x = neighbour.position.x + halfWidthX(neighbour) + kNewBodyGap + half_width;
    body.position.z = neighbour.position.z;
  } else if (!structure.bodies.empty()) {
    double right = -1e300;
    for (const Body& other : structure.bodies) right = std::max(right, other.position.x + halfWidthX(other));
    body.position.x = right + kNewBodyGap + half_width;
  }
  // Never inside another body: step past whatever it would overlap (each step moves it
  // right of one body, so as many steps as bodies suffice).
  for (std::size_t step = 0; step <= structure.bodies.size(); ++step) {
    bool moved = false;
    for (const Body& other : structure.bodies) {
      if (penetrationDepth(placedShape(body), placedShape(other)) <= -kNewBodyGap + kStartOverlapTolerance) continue;
      body.position.x = other.position.x + halfWidthX(other) + kNewBodyGap + half_width;
      moved = true;
    }
    if (!moved) break;
  }
  structure.bodies.push_back(body);
  return structure.bodies.size() - 1;
}

double bottomOf(const Body& body) { return lowestPoint(placedShape(body)); }

bool restsOnGround(const Body& body) { return std::abs(bottomOf(body)) <= kStartOverlapTolerance; }

void keepBottomOnGround(Body& body, const Body& before) {
  if (!restsOnGround(before)) return;
  body.position.y += bottomOf(before) - bottomOf(body);
}

Vec3 meetingPoint(const Body& a, const Body& b) {
  const PlacedShape pa = placedShape(a), pb = placedShape(b);
  // Two boxes whose faces are parallel: per axis of `a`, the middle of the range the two
  // share (or of the gap between them). That is the centre of a shared face, of an overlap,
  // or of the nearest points.
  auto parallel = [&] {
    for (const Vec3& axis_b : pb.axes)
      if (std::none_of(pa.axes.begin(), pa.axes.end(), [&](const Vec3& axis_a) { return std::abs(std::abs(dot(axis_a, axis_b)) - 1.0) < 1e-9; }))
        return false;
    return true;
  };
  if (a.shape == BodyShape::Box && b.shape == BodyShape::Box && parallel()) {
    const Vec3 offset = pb.centre - pa.centre;
    Vec3 local;
    for (int i = 0; i < 3; ++i) {
      const double centre_b = dot(offset, pa.axes[i]);
      const double reach_b = halfExtentAlong(pb, pa.axes[i]);
      const double low = std::max(-component(pa.half_extents, i), centre_b - reach_b);
      const double high = std::min(component(pa.half_extents, i), centre_b + reach_b);
      component(local, i) = (low + high) * 0.5;
    }
    return pa.centre + pa.axes[0] * local.x + pa.axes[1] * local.y + pa.axes[2] * local.z;
  }
  auto closest_on_box = [](const PlacedShape& box, Vec3 p) {
    const Vec3 offset = p - box.centre;
    Vec3 q = box.centre;
    for (int i = 0; i < 3; ++i) {
      const double h = component(box.half_extents, i);
      q = q + box.axes[i] * std::clamp(dot(offset, box.axes[i]), -h, h);
    }
    return q;
  };
  // A sphere: the nearest points lie on the line from its centre to the other shape.
  if (a.shape == BodyShape::Sphere || b.shape == BodyShape::Sphere) {
    const PlacedShape& sphere = a.shape == BodyShape::Sphere ? pa : pb;
    const PlacedShape& other = a.shape == BodyShape::Sphere ? pb : pa;
    const Vec3 on_other = other.shape == BodyShape::Sphere
                              ? other.centre + normalised(sphere.centre - other.centre) * other.radius
                              : closest_on_box(other, sphere.centre);
    const Vec3 towards = on_other - sphere.centre;
    if (length(towards) < 1e-12) return sphere.centre;  // its centre is inside the box
    return (on_other + sphere.centre + normalised(towards) * sphere.radius) * 0.5;
  }
  // Two boxes at an angle: the nearest points (a point both share when they overlap), by
  // projecting onto one box and then the other until the points settle.
  Vec3 on_b = (pa.centre + pb.centre) * 0.5, on_a = on_b;
  for (int step = 0; step < 64; ++step) {
    on_a = closest_on_box(pa, on_b);
    const Vec3 next = closest_on_box(pb, on_a);
    const bool settled = length(next - on_b) < 1e-12;
    on_b = next;
    if (settled) break;
  }
  return (on_a + on_b) * 0.5;
}

Vec3 hingeAxisVector(HingeAxis axis) {
  switch (axis) {
    case HingeAxis::Yaw: return {0.0, 1.0, 0.0};
    case HingeAxis::Roll: return {0.0, 0.0, 1.0};
    case HingeAxis::Pitch: break;
  }
  return {1.0, 0.0, 0.0};
}

std::optional<std::size_t> addHinge(Project& project, std::size_t body0, std::size_t body1, std::string& error,
                                    HingeAxis axis) {
  Structure& structure = project.structure;
  if (!checkJoinable(structure, body0, body1, error)) return std::nullopt;
  const Body& a = structure.bodies[body0];
  const Body& b = structure.bodies[body1];
  HingeJoint hinge;
  hinge.name = uniqueName(structure, "Hinge");
  hinge.body0 = a.name;
  hinge.body1 = b.name;
  hinge.anchor = meetingPoint(a, b);
  hinge.axis = hingeAxisVector(axis);
  hinge.limit_low_deg = -90.0;
  hinge.limit_high_deg = 90.0;
  structure.hinges.push_back(hinge);
  project.task.controlled_joints.push_back(hinge.name);
  return structure.hinges.size() - 1;
}

std::optional<std::size_t> addFixedJoint(Project& project, std::size_t body0, std::size_t body1, std::string& error) {
  Structure& structure = project.structure;
  if (!checkJoinable(structure, body0, body1, error)) return std::nullopt;
  FixedJoint joint;
  joint.name = uniqueName(structure, "Fixed");
  joint.body0 = structure.bodies[body0].name;
  joint.body1 = structure.bodies[body1].name;
  structure.fixed_joints.push_back(joint);
  return structure.fixed_joints.size() - 1;
}

bool renameBody(Project& project, std::size_t body, const std::string& name) {
  Structure& structure = project.structure;
  if (body >= structure.bodies.size() || name.empty()) return false;
  std::string old_name = structure.bodies[body].name;
  if (name == old_name) return true;
  if (nameTaken(structure, name)) return false;
  structure.bodies[body].name = name;
  auto follow = [&](std::string& reference) {
    if (reference == old_name) reference = name;
  };
  for (HingeJoint& hinge : structure.hinges) follow(hinge.body0), follow(hinge.body1);
  for (FixedJoint& joint : structure.fixed_joints) follow(joint.body0), follow(joint.body1);
  Task& task = project.task;
  for (PositionGoal& goal : task.body_position_goals) follow(goal.body);
  for (VelocityGoal& goal : task.body_velocity_goals) follow(goal.body);
  for (KeyPose& pose : task.key_poses)
    for (KeyPoseTarget& target : pose.targets) follow(target.body);
  for (std::string& foot : task.foot_bodies) follow(foot);
  for (UprightRequirement& requirement : task.upright) follow(requirement.body);
  follow(task.controller.balance.body);
  renameKey(task.energy_weights, old_name, name);
  return true;
}

bool renameHinge(Project& project, std::size_t hinge, const std::string& name) {
  Structure& structure = project.structure;
  if (hinge >= structure.hinges.size() || name.empty()) return false;
  std::string old_name = structure.hinges[hinge].name;
  if (name == old_name) return true;
  if (nameTaken(structure, name)) return false;
  structure.hinges[hinge].name = name;
  auto follow = [&](std::string& reference) {
    if (reference == old_name) reference = name;
  };
  for (std::string& controlled : project.task.controlled_joints) follow(controlled);
  for (MirroredJoints& pair : project.task.controller.mirrored) follow(pair.left), follow(pair.right);
  renameKey(project.evolution.ga.joint_gene_ranges, old_name, name);
  return true;
}

void deleteHinge(Project& project, std::size_t hinge) {
  Structure& structure = project.structure;
  if (hinge >= structure.hinges.size()) return;
  std::string name = structure.hinges[hinge].name;
  structure.hinges.erase(structure.hinges.begin() + static_cast<std::ptrdiff_t>(hinge));
  std::erase(project.task.controlled_joints, name);
  std::erase_if(project.task.controller.mirrored,
                [&](const MirroredJoints& pair) { return pair.left == name || pair.right == name; });
  project.evolution.ga.joint_gene_ranges.erase(name);
}

void deleteFixedJoint(Project& project, std::size_t joint) {
  Structure& structure = project.structure;
  if (joint >= structure.fixed_joints.size()) return;
  structure.fixed_joints.erase(structure.fixed_joints.begin() + static_cast<std::ptrdiff_t>(joint));
}

void deleteBodies(Project& project, const std::vector<std::size_t>& bodies) {
  Structure& structure = project.structure;
  std::set<std::string> names;
  for (std::size_t index : bodies)
    if (index < structure.bodies.size()) names.insert(structure.bodies[index].name);
  auto gone = [&](const std::string& name) { return names.count(name) > 0; };
  std::erase_if(structure.bodies, [&](const Body& body) { return gone(body.name); });
  for (std::size_t i = structure.hinges.size(); i-- > 0;)
    if (gone(structure.hinges[i].body0) || gone(structure.hinges[i].body1)) deleteHinge(project, i);
  std::erase_if(structure.fixed_joints, [&](const FixedJoint& j) { return gone(j.body0) || gone(j.body1); });
  Task& task = project.task;
  std::erase_if(task.body_position_goals, [&](const PositionGoal& goal) { return gone(goal.body); });
  std::erase_if(task.body_velocity_goals, [&](const VelocityGoal& goal) { return gone(goal.body); });
  for (KeyPose& pose : task.key_poses)
    std::erase_if(pose.targets, [&](const KeyPoseTarget& target) { return gone(target.body); });
  for (const std::string& name : names) task.energy_weights.erase(name);
  std::erase_if(task.foot_bodies, gone);
  std::erase_if(task.upright, [&](const UprightRequirement& requirement) { return gone(requirement.body); });
  if (gone(task.controller.balance.body)) task.controller.balance.body.clear();  // no body, no feedback
}

std::vector<std::size_t> duplicateBodies(Project& project, const std::vector<std::size_t>& bodies) {
  Structure& structure = project.structure;
  std::map<std::string, std::string> copy_of;
  std::vector<std::size_t> copies;
  double shift = 0.0;
  for (std::size_t index : bodies)
    if (index < structure.bodies.size()) shift = std::max(shift, 2.0 * halfWidthX(structure.bodies[index]) + 0.2);
  for (std::size_t index : bodies) {
    if (index >= structure.bodies.size()) continue;
    Body copy = structure.bodies[index];
    copy.name = uniqueName(structure, copy.name + "_copy");
    copy.position.z += shift;
    copy.source = {};
    copy_of[structure.bodies[index].name] = copy.name;
    structure.bodies.push_back(copy);
    copies.push_back(structure.bodies.size() - 1);
  }
  auto both_copied = [&](const auto& joint) { return copy_of.count(joint.body0) && copy_of.count(joint.body1); };
  std::size_t hinge_count = structure.hinges.size();
  for (std::size_t i = 0; i < hinge_count; ++i) {
    if (!both_copied(structure.hinges[i])) continue;
    HingeJoint copy = structure.hinges[i];
    copy.name = uniqueName(structure, copy.name + "_copy");
    copy.body0 = copy_of[copy.body0];
    copy.body1 = copy_of[copy.body1];
    copy.anchor.z += shift;
    copy.source = {};
    structure.hinges.push_back(copy);
    project.task.controlled_joints.push_back(copy.name);
  }
  std::size_t fixed_count = structure.fixed_joints.size();
  for (std::size_t i = 0; i < fixed_count; ++i) {
    if (!both_copied(structure.fixed_joints[i])) continue;
    FixedJoint copy = structure.fixed_joints[i];
    copy.name = uniqueName(structure, (copy.name.empty() ? "Fixed" : copy.name) + "_copy");
    copy.body0 = copy_of[copy.body0];
    copy.body1 = copy_of[copy.body1];
    copy.source = {};
    structure.fixed_joints.push_back(copy);
  }
  return copies;
}

std::string mirroredName(const std::string& name) {
  std::string out = name;
  if (swapSideWords(out)) return out;
  auto is_separator = [](char c) { return c == '_' || c == '.' || c == '-' || c == ' '; };
  auto other_side = [](char c) { return c == 'L' ? 'R' : (c == 'R' ? 'L' : (c == 'l' ? 'r' : 'l')); };
  auto is_side = [](char c) { return c == 'L' || c == 'R' || c == 'l' || c == 'r'; };
  // Suffix: "Arm_L", "arm.l".
  if (out.size() >= 3 && is_side(out.back()) && is_separator(out[out.size() - 2])) {
    out.back() = other_side(out.back());
    return out;
  }
  // Suffix without a separator, after a lower-case letter or a digit: "LegL", "Hand2R".
  if (out.size() >= 3 && (out.back() == 'L' || out.back() == 'R') &&
      (std::islower(static_cast<unsigned char>(out[out.size() - 2])) ||
       std::isdigit(static_cast<unsigned char>(out[out.size() - 2])))) {
    out.back() = other_side(out.back());
    return out;
  }
  // Prefix: "LArm", "L_Arm", "l_arm".
  if (out.size() >= 2 && is_side(out[0]) &&
      (is_separator(out[1]) || std::isupper(static_cast<unsigned char>(out[1])) ||
       std::isdigit(static_cast<unsigned char>(out[1])))) {
    out[0] = other_side(out[0]);
    return out;
  }
  return out;
}

std::vector<std::size_t> mirrorBodies(Project& project, const std::vector<std::size_t>& bodies) {
  Structure& structure = project.structure;
  std::map<std::string, std::string> counterpart;  // original -> mirrored name (itself if it has no side)
  std::vector<std::size_t> results;
  for (std::size_t index : bodies) {
    if (index >= structure.bodies.size()) continue;
    Body original = structure.bodies[index];
    std::string name = mirroredName(original.name);
    counterpart[original.name] = name;
    if (name == original.name) continue;  // no side: it is its own mirror image
    Body mirrored = original;
    mirrored.name = name;
    mirrored.position = mirroredPoint(original.position);
    mirrored.orientation = mirroredRotation(original.orientation);
    mirrored.com_offset = mirroredPoint(original.com_offset);
    mirrored.source = {};
    if (auto existing = structure.findBody(name)) {
      mirrored.colour = structure.bodies[*existing].colour;
      mirrored.source = structure.bodies[*existing].source;
      structure.bodies[*existing] = mirrored;
      results.push_back(*existing);
    } else {
      structure.bodies.push_back(mirrored);
      results.push_back(structure.bodies.size() - 1);
    }
  }
  auto mapped = [&](const std::string& body) -> std::optional<std::string> {
    if (auto found = counterpart.find(body); found != counterpart.end()) return found->second;
    if (mirroredName(body) == body && structure.findBody(body)) return body;  // a centre body, e.g. the torso
    return std::nullopt;
  };
  std::size_t hinge_count = structure.hinges.size();
  for (std::size_t i = 0; i < hinge_count; ++i) {
    HingeJoint original = structure.hinges[i];
    auto body0 = mapped(original.body0), body1 = mapped(original.body1);
    if (!counterpart.count(original.body0) && !counterpart.count(original.body1)) continue;
    if (!body0 || !body1 || (*body0 == original.body0 && *body1 == original.body1)) continue;
    HingeJoint mirrored = original;
    mirrored.name = mirroredName(original.name);
    if (mirrored.name == original.name) mirrored.name = uniqueName(structure, original.name + "_mirrored");
    mirrored.body0 = *body0;
    mirrored.body1 = *body1;
    mirrored.anchor = mirroredPoint(original.anchor);
    mirrored.axis = {original.axis.x, -original.axis.y, -original.axis.z};
    mirrored.source = {};
    if (auto existing = structure.findHinge(mirrored.name)) {
      structure.hinges[*existing] = mirrored;
    } else {
      structure.hinges.push_back(mirrored);
      auto& controlled = project.task.controlled_joints;
      if (std::find(controlled.begin(), controlled.end(), original.name) != controlled.end())
        controlled.push_back(mirrored.name);
    }
  }
  std::size_t fixed_count = structure.fixed_joints.size();
  for (std::size_t i = 0; i < fixed_count; ++i) {
    FixedJoint original = structure.fixed_joints[i];
    if (!counterpart.count(original.body0) && !counterpart.count(original.body1)) continue;
    auto body0 = mapped(original.body0), body1 = mapped(original.body1);
    if (!body0 || !body1 || (*body0 == original.body0 && *body1 == original.body1)) continue;
    if (jointExists(structure, *body0, *body1)) continue;
    FixedJoint mirrored = original;
    mirrored.name = original.name.empty() ? "" : mirroredName(original.name);
    if (!mirrored.name.empty() && (mirrored.name == original.name || nameTaken(structure, mirrored.name)))
      mirrored.name = uniqueName(structure, original.name + "_mirrored");
    mirrored.body0 = *body0;
    mirrored.body1 = *body1;
    mirrored.source = {};
    structure.fixed_joints.push_back(mirrored);
  }
  return results;
}

Vec3 centreOfMass(const Structure& structure) {
  Vec3 weighted;
  double total = 0.0;
  for (const Body& body : structure.bodies) {
    if (body.is_static) continue;
    Vec3 com = body.position + rotate(quatFromAngleAxis(body.orientation), body.com_offset);
    weighted = weighted + com * body.mass;
    total += body.mass;
  }
  return total > 0.0 ? weighted / total : Vec3{};
}

}  // namespace gac::editor
