#include "core/sim/compile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <string>

#include "core/model/enum_names.hpp"
#include "core/model/genome_layout.hpp"
#include "core/sim/shape_overlap.hpp"
#include "core/util/vec_math.hpp"

namespace gac::sim {

namespace {

// Bodies closer than this (length units) at the start count as touching: they never collide.
constexpr double kTouchingMargin = 0.005;

bool finite(double v) { return std::isfinite(v); }
bool finite(const Vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
std::string quoted(const std::string& s) { return "\"" + s + "\""; }
std::string number(double v) {
  std::string text = std::to_string(v);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

/// Joins bodies into connected sets; a joint inside one set closes a loop.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  bool join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

/// One joint of the tree as seen from a body: the neighbour and the joint that leads there.
struct Edge {
  int other = -1;
  int hinge = -1;  // -1: fixed joint
};

class Compiler {
 public:
  explicit Compiler(const Project& project) : project_(project) {}

  Result<Model> run() {
    checkScene();
    compileBodies();
    compileHinges();
    checkFixedJoints();
    buildTrees();
    compileTask();
    compileGeneRanges();
    compileController();
    if (diagnostics_.hasErrors()) return Result<Model>::failure(std::move(diagnostics_));
    buildGroups();
    computeComAndCollisions();
    return Result<Model>(std::move(model_), std::move(diagnostics_));
  }

 private:
  /// The element's own place if it was read from a file, else its model path.
  static SourceRef where(const SourceRef& source, const std::string& path) {
    if (!source.file.empty() || source.line != 0) {
      SourceRef ref = source;
      if (ref.element.empty()) ref.element = path;
      return ref;
    }
    return SourceRef{"", 0, path};
  }
  void error(const SourceRef& at, std::string message) { diagnostics_.error(at, std::move(message)); }
  void warning(const SourceRef& at, std::string message) { diagnostics_.warning(at, std::move(message)); }

  void checkScene() {
    const Scene& scene = project_.scene;
    model_.scene = scene;
    auto at = [](const char* field) { return SourceRef{"", 0, std::string("/scene/") + field}; };
    if (!finite(scene.gravity)) error(at("gravity"), "gravity must be finite");
    if (!(scene.physics_step > 0.0 && scene.physics_step <= 0.1))
      error(at("physics_step"), "physics step must be in (0, 0.1] seconds, got " + number(scene.physics_step));
    if (!(scene.control_interval > 0.0 && finite(scene.control_interval)))
      error(at("control_interval"), "control interval must be positive, got " + number(scene.control_interval));
    if (scene.solver_iterations < 1 || scene.solver_iterations > 1000)
      error(at("solver_iterations"), "solver iterations must be in [1, 1000], got " +
                                         std::to_string(scene.solver_iterations));
    if (!(scene.playback_rate > 0.0 && finite(scene.playback_rate)))
      error(at("playback_rate"), "playback rate must be positive, got " + number(scene.playback_rate));
    if (!(scene.blow_up_speed > 0.0)) error(at("blow_up_speed"), "blow-up speed must be positive");
    if (!(scene.ground_static_friction >= 0.0 && finite(scene.ground_static_friction)))
      error(at("ground_static_friction"), "friction must be finite and not negative");
    if (!(scene.ground_dynamic_friction >= 0.0 && finite(scene.ground_dynamic_friction)))
      error(at("ground_dynamic_friction"), "friction must be finite and not negative");
    if (!(scene.ground_restitution >= 0.0 && scene.ground_restitution <= 1.0))
      error(at("ground_restitution"), "restitution must be in [0, 1]");
    if (diagnostics_.hasErrors()) return;
    const double ratio = scene.control_interval / scene.physics_step;
    model_.steps_per_control = std::max(1, static_cast<int>(std::lround(ratio)));
    model_.control_interval = model_.steps_per_control * scene.physics_step;
    if (std::abs(ratio - model_.steps_per_control) > 1e-6 * ratio)
      warning(at("control_interval"), "control interval " + number(scene.control_interval) +
                                          " s is not a whole number of physics steps; using " +
                                          std::to_string(model_.steps_per_control) + " steps (" +
                                          number(model_.control_interval) + " s)");
  }

  void compileBodies() {
    const auto& bodies = project_.structure.bodies;
    model_.structure_offset = project_.evolution.structure_position;
    std::set<std::string> names;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& body = bodies[i];
      const SourceRef at = where(body.source, "/structure/bodies/" + std::to_string(i));
      const std::string label = "body " + quoted(body.name);
      if (body.name.empty()) error(at, "body " + std::to_string(i) + " has no name");
      else if (!names.insert(body.name).second) error(at, label + ": another body has the same name");
      if (!finite(body.position) || !finite(body.com_offset) || !finite(body.orientation.angle_deg) ||
          !finite(body.orientation.axis))
        error(at, label + ": position, orientation and centre of mass must be finite numbers");
      const bool rotated = body.orientation.angle_deg != 0.0;
      if (rotated && !(length(body.orientation.axis) > 1e-9))
        error(at, label + ": orientation axis is zero");
      if (body.shape == BodyShape::Box) {
        const Vec3 e = body.half_extents;
        if (!(e.x > 0.0 && e.y > 0.0 && e.z > 0.0 && finite(e)))
          error(at, label + ": box dimensions must be positive");
      } else if (!(body.radius > 0.0 && finite(body.radius))) {
        error(at, label + ": sphere radius must be positive");
      }
      if (!body.is_static && !(body.mass > 0.0 && finite(body.mass)))
        error(at, label + ": mass must be positive, got " + number(body.mass));

      ModelBody compiled;
      compiled.name = body.name;
      compiled.shape = body.shape;
      compiled.half_extents = body.half_extents;
      compiled.radius = body.radius;
      compiled.is_static = body.is_static;
      compiled.mass = body.is_static ? 0.0 : body.mass;
      compiled.com_offset = body.com_offset;
      compiled.position = body.position + model_.structure_offset;
      if (rotated && length(body.orientation.axis) > 1e-9)
        compiled.orientation = quatFromAxisAngle(normalised(body.orientation.axis), radians(body.orientation.angle_deg));
      compiled.com_position = compiled.position + rotate(compiled.orientation, compiled.com_offset);
      compiled.inertia = shapeInertia(body);
      compiled.source = at;
      model_.bodies.push_back(compiled);
      if (project_.scene.has_ground && !diagnostics_.hasErrors() && lowestPoint(compiled) < -1e-6)
        warning(at, label + ": starts below the ground (y = 0); the ground will push it out");
    }
    if (std::none_of(bodies.begin(), bodies.end(), [](const Body& b) { return !b.is_static; }))
      warning(SourceRef{"", 0, "/structure/bodies"}, "the structure has no dynamic body: nothing will move");
  }

  static Vec3 shapeInertia(const Body& body) {
    if (body.is_static) return {};
    if (body.shape == BodyShape::Sphere) {
      const double i = 0.4 * body.mass * body.radius * body.radius;
      return {i, i, i};
    }
    const Vec3 e = body.half_extents;
    const double k = body.mass / 3.0;
    return {k * (e.y * e.y + e.z * e.z), k * (e.x * e.x + e.z * e.z), k * (e.x * e.x + e.y * e.y)};
  }

  static double lowestPoint(const ModelBody& body) {
    if (body.shape == BodyShape::Sphere) return body.position.y - body.radius;
    const Vec3 ex = rotate(body.orientation, {body.half_extents.x, 0, 0});
    const Vec3 ey = rotate(body.orientation, {0, body.half_extents.y, 0});
    const Vec3 ez = rotate(body.orientation, {0, 0, body.half_extents.z});
    return body.position.y - std::abs(ex.y) - std::abs(ey.y) - std::abs(ez.y);
  }

  /// The index of a joint's body, or -1 with an error.
  int jointBody(const std::string& name, const SourceRef& at, const std::string& label, const char* role) {
    const auto index = project_.structure.findBody(name);
    if (!index) {
      error(at, label + ": " + role + " " + quoted(name) + " is not a body of the structure");
      return -1;
    }
    return static_cast<int>(*index);
  }

  /// Common checks of both joint kinds; returns false if the bodies are unusable.
  bool checkJointBodies(int body0, int body1, const SourceRef& at, const std::string& label) {
    if (body0 < 0 || body1 < 0) return false;
    if (body0 == body1) {
      error(at, label + ": joins body " + quoted(model_.bodies[body0].name) + " to itself");
      return false;
    }
    bool ok = true;
    for (int b : {body0, body1}) {
      if (project_.structure.bodies[b].is_static) {
        error(at, label + ": static body " + quoted(model_.bodies[b].name) +
                      " cannot be part of a character (make it dynamic or remove the joint)");
        ok = false;
      }
    }
    return ok;
  }

  void compileHinges() {
    const auto& hinges = project_.structure.hinges;
    std::set<std::string> names;
    for (std::size_t i = 0; i < hinges.size(); ++i) {
      const HingeJoint& hinge = hinges[i];
      const SourceRef at = where(hinge.source, "/structure/hinges/" + std::to_string(i));
      const std::string label = "hinge " + quoted(hinge.name);
      if (hinge.name.empty()) error(at, "hinge " + std::to_string(i) + " has no name");
      else if (!names.insert(hinge.name).second) error(at, label + ": another hinge has the same name");
      ModelHinge compiled;
      compiled.name = hinge.name;
      compiled.source = at;
      compiled.body0 = jointBody(hinge.body0, at, label, "actor0");
      compiled.body1 = jointBody(hinge.body1, at, label, "actor1");
      usable_hinge_.push_back(checkJointBodies(compiled.body0, compiled.body1, at, label));
      if (!finite(hinge.anchor)) error(at, label + ": anchor must be finite");
      compiled.anchor = hinge.anchor + model_.structure_offset;
      if (!(finite(hinge.axis) && length(hinge.axis) > 1e-9)) error(at, label + ": axis is zero or not finite");
      else compiled.axis = normalised(hinge.axis);
      if (!(finite(hinge.max_force) && hinge.max_force >= 0.0))
        error(at, label + ": max force must be finite and not negative, got " + number(hinge.max_force));
      compiled.max_force = hinge.max_force;
      if (!finite(hinge.limit_low_deg) || !finite(hinge.limit_high_deg)) {
        error(at, label + ": limits must be finite");
      } else if (hinge.isLimited()) {
        if (hinge.limit_low_deg > hinge.limit_high_deg)
          error(at, label + ": low limit " + number(hinge.limit_low_deg) + " is above high limit " +
                        number(hinge.limit_high_deg));
        else if (hinge.limit_low_deg > 0.0 || hinge.limit_high_deg < 0.0)
          warning(at, label + ": the initial pose (angle 0) is outside the limits [" + number(hinge.limit_low_deg) +
                          ", " + number(hinge.limit_high_deg) + "] degrees; the limit pushes the joint in at the start");
        compiled.limited = true;
        compiled.limit_low = radians(hinge.limit_low_deg);
        compiled.limit_high = radians(hinge.limit_high_deg);
      }
      model_.hinges.push_back(compiled);
    }
  }

  void checkFixedJoints() {
    const auto& joints = project_.structure.fixed_joints;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const FixedJoint& joint = joints[i];
      const SourceRef at = where(joint.source, "/structure/fixed_joints/" + std::to_string(i));
      const std::string label =
          "fixed joint " + (joint.name.empty() ? std::to_string(i) : quoted(joint.name));
      const int body0 = jointBody(joint.body0, at, label, "actor0");
      const int body1 = jointBody(joint.body1, at, label, "actor1");
      fixed_bodies_.push_back({body0, body1});
      usable_fixed_.push_back(checkJointBodies(body0, body1, at, label));
    }
  }

  /// Every joint becomes a tree edge; a joint between already connected bodies is a loop.
  void buildTrees() {
    const std::size_t n = model_.bodies.size();
    DisjointSets sets(n);
    edges_.assign(n, {});
    auto add = [&](int a, int b, int hinge, const SourceRef& at, const std::string& label) {
      if (!sets.join(a, b)) {
        error(at, label + ": closes a loop of joints between " + quoted(model_.bodies[a].name) + " and " +
                      quoted(model_.bodies[b].name) + " (a character must be a tree)");
        return;
      }
      edges_[a].push_back({b, hinge});
      edges_[b].push_back({a, hinge});
    };
    for (std::size_t i = 0; i < model_.hinges.size(); ++i)
      if (usable_hinge_[i])
        add(model_.hinges[i].body0, model_.hinges[i].body1, static_cast<int>(i), model_.hinges[i].source,
            "hinge " + quoted(model_.hinges[i].name));
    const auto& fixed = project_.structure.fixed_joints;
    for (std::size_t i = 0; i < fixed.size(); ++i)
      if (usable_fixed_[i])
        add(fixed_bodies_[i].first, fixed_bodies_[i].second, -1,
            where(fixed[i].source, "/structure/fixed_joints/" + std::to_string(i)),
            "fixed joint " + (fixed[i].name.empty() ? std::to_string(i) : quoted(fixed[i].name)));
  }

  void compileTask() {
    const Task& task = project_.task;
    if (task.time_steps.empty()) error(SourceRef{"", 0, "/task/time_steps"}, "at least one time step is needed");
    double start = 0.0;
    for (std::size_t i = 0; i < task.time_steps.size(); ++i) {
      const double length_s = task.time_steps[i];
      if (!(length_s > 0.0 && finite(length_s)))
        error(SourceRef{"", 0, "/task/time_steps/" + std::to_string(i)},
              "time step " + std::to_string(i + 1) + " must last a positive number of seconds, got " + number(length_s));
      model_.time_steps.push_back(length_s);
      model_.time_step_starts.push_back(start);
      start += length_s;
    }
    model_.duration = start;

    std::set<std::string> seen;
    for (std::size_t i = 0; i < task.controlled_joints.size(); ++i) {
      const std::string& name = task.controlled_joints[i];
      const SourceRef at{"", 0, "/task/controlled_joints/" + std::to_string(i)};
      const auto hinge = model_.findHinge(name);
      if (!hinge) {
        const bool is_fixed = std::any_of(project_.structure.fixed_joints.begin(), project_.structure.fixed_joints.end(),
                                          [&](const FixedJoint& j) { return !j.name.empty() && j.name == name; });
        error(at, "controlled joint " + quoted(name) +
                      (is_fixed ? " is a fixed joint; only hinges can be controlled" : " is not a hinge of the structure"));
        continue;
      }
      if (!seen.insert(name).second) {
        error(at, "controlled joint " + quoted(name) + " is listed twice");
        continue;
      }
      model_.hinges[*hinge].controlled = static_cast<int>(model_.controlled_hinges.size());
      model_.controlled_hinges.push_back(*hinge);
    }

    model_.is_foot.assign(model_.bodies.size(), 0);
    for (std::size_t i = 0; i < task.foot_bodies.size(); ++i) {
      const auto body = model_.findBody(task.foot_bodies[i]);
      if (!body)
        error(SourceRef{"", 0, "/task/foot_bodies/" + std::to_string(i)},
              "foot body " + quoted(task.foot_bodies[i]) + " is not a body of the structure");
      else model_.is_foot[*body] = 1;
    }

    const int dimension = project_.evolution.ga.genotype_dimension;
    const auto expected = static_cast<int>(task.genomeLength());
    if (dimension != 0 && dimension != expected)
      error(SourceRef{"", 0, "/evolution/ga/genotype_dimension"},
            "genotype dimension " + std::to_string(dimension) + " does not match " + describeGenomeLength(task) +
                " = " + std::to_string(expected));
  }

  /// The genome layout and the gait controller's ranges, body and signals.
  void compileController() {
    const Task& task = project_.task;
    const ControllerSettings& controller = task.controller;
    model_.layout = genomeLayout(task);
    model_.controller = controller;
    if (controller.kind != ControllerKind::Gait) return;
    const std::string base = "/task/controller";
    if (!(controller.tracking_gain >= 0.0) || !finite(controller.tracking_gain))
      error(SourceRef{"", 0, base + "/tracking_gain"}, "tracking gain must be a non-negative number");
    if (!(controller.ramp_seconds >= 0.0) || !finite(controller.ramp_seconds))
      error(SourceRef{"", 0, base + "/ramp_seconds"}, "ramp time must be a non-negative number of seconds");
    model_.shared_frequency_range = project_.evolution.ga.gene_ranges.frequency_rad_per_s;
    for (std::size_t j = 0; j < model_.controlled_hinges.size(); ++j) {
      const ModelHinge& hinge = model_.hinges[model_.controlled_hinges[j]];
      // The offset spans the joint's range of motion (the start pose is angle 0).
      model_.offset_ranges.push_back(hinge.limited ? GeneRange{hinge.limit_low, hinge.limit_high}
                                                   : GeneRange{-model_.gene_ranges[j][0].max, model_.gene_ranges[j][0].max});
    }
    for (std::size_t i = 0; i < controller.mirrored.size(); ++i) {
      const MirroredJoints& pair = controller.mirrored[i];
      const SourceRef at{"", 0, base + "/mirrored/" + std::to_string(i)};
      for (const std::string* name : {&pair.left, &pair.right}) {
        const auto hinge = model_.findHinge(*name);
        if (!hinge) error(at, "mirrored joint " + quoted(*name) + " is not a hinge of the structure");
        else if (model_.hinges[*hinge].controlled < 0)
          warning(at, "mirrored joint " + quoted(*name) + " is not controlled; the pair is ignored");
      }
      if (pair.left == pair.right) error(at, "a joint cannot mirror itself (" + quoted(pair.left) + ")");
    }
    for (std::size_t j = 0; j < model_.layout.joints; ++j)
      if (model_.layout.mirrored[j]) {
        const std::size_t driver = model_.layout.driver_joint[model_.layout.driver_of[j]];
        if (model_.gene_ranges[j] != model_.gene_ranges[driver])
          warning(SourceRef{"", 0, base + "/mirrored"},
                  "mirrored joint " + quoted(model_.hinges[model_.controlled_hinges[j]].name) +
                      " has gene ranges of its own; it uses those of " +
                      quoted(model_.hinges[model_.controlled_hinges[driver]].name));
      }
    const BalanceFeedback& balance = controller.balance;
    if (balance.body.empty()) return;
    const auto body = model_.findBody(balance.body);
    if (!body || model_.bodies[*body].is_static)
      error(SourceRef{"", 0, base + "/balance/body"}, "balance body " + quoted(balance.body) + " is not a moving body");
    else model_.balance_body = *body;
    if (!(balance.max_gain > 0.0) || !finite(balance.max_gain))
      error(SourceRef{"", 0, base + "/balance/max_gain"}, "the largest balance gain must be a positive number");
    if (!finite(balance.forward_speed))
      error(SourceRef{"", 0, base + "/balance/forward_speed"}, "the forward speed must be a number");
    model_.balance_signals = balance.signals;
    model_.max_balance_gain = balance.max_gain;
  }

  /// Checks one joint's ranges and converts them to radians.
  JointGeneRanges convertRanges(const SinusoidRanges& ranges, const std::string& path) {
    const std::pair<const GeneRange*, const char*> parts[] = {{&ranges.amplitude_deg, "amplitude_deg"},
                                                              {&ranges.frequency_rad_per_s, "frequency_rad_per_s"},
                                                              {&ranges.phase_deg, "phase_deg"}};
    for (const auto& [range, name] : parts)
      if (!(finite(range->min) && finite(range->max) && range->min <= range->max))
        error(SourceRef{"", 0, path + "/" + name},
              std::string(name) + " range [" + number(range->min) + ", " + number(range->max) +
                  "] must be finite with min <= max");
    return {GeneRange{radians(ranges.amplitude_deg.min), radians(ranges.amplitude_deg.max)},
            ranges.frequency_rad_per_s,
            GeneRange{radians(ranges.phase_deg.min), radians(ranges.phase_deg.max)}};
  }

  void compileGeneRanges() {
    const GaSettings& ga = project_.evolution.ga;
    const JointGeneRanges defaults = convertRanges(ga.gene_ranges, "/evolution/ga/gene_ranges");
    for (const auto& [joint, ranges] : ga.joint_gene_ranges) {
      const std::string path = "/evolution/ga/joint_gene_ranges/" + joint;
      const auto hinge = model_.findHinge(joint);
      if (!hinge) error(SourceRef{"", 0, path}, "gene ranges for " + quoted(joint) + ", which is not a hinge");
      else if (model_.hinges[*hinge].controlled < 0)
        warning(SourceRef{"", 0, path}, "gene ranges for " + quoted(joint) + ", which is not a controlled joint");
    }
    for (int hinge : model_.controlled_hinges) {
      const auto found = ga.joint_gene_ranges.find(model_.hinges[hinge].name);
      model_.gene_ranges.push_back(
          found == ga.joint_gene_ranges.end()
              ? defaults
              : convertRanges(found->second, "/evolution/ga/joint_gene_ranges/" + found->first));
    }
  }

  /// Splits the dynamic bodies into trees, picks each root and lays out Bullet's links.
  void buildGroups() {
    const std::size_t n = model_.bodies.size();
    std::vector<char> visited(n, 0);
    for (std::size_t first = 0; first < n; ++first) {
      if (visited[first] || model_.bodies[first].is_static) continue;
      // Collect the tree that contains `first`.
      std::vector<int> members{static_cast<int>(first)};
      visited[first] = 1;
      for (std::size_t k = 0; k < members.size(); ++k)
        for (const Edge& edge : edges_[members[k]])
          if (!visited[edge.other]) {
            visited[edge.other] = 1;
            members.push_back(edge.other);
          }
      addGroup(members);
    }
  }

  void addGroup(const std::vector<int>& members) {
    // Root: the body whose COM is nearest the tree's COM (lowest index on ties).
    double mass = 0.0;
    Vec3 weighted;
    for (int b : members) {
      mass += model_.bodies[b].mass;
      weighted = weighted + model_.bodies[b].mass * model_.bodies[b].com_position;
    }
    const Vec3 centre = (1.0 / mass) * weighted;
    int root = members.front();
    double best = std::numeric_limits<double>::infinity();
    for (int b : members) {
      const double distance = length(model_.bodies[b].com_position - centre);
      if (distance < best || (distance == best && b < root)) {
        best = distance;
        root = b;
      }
    }

    const int group_index = static_cast<int>(model_.groups.size());
    ModelGroup group;
    group.root_body = root;
    group.bodies.push_back(root);
    model_.bodies[root].group = group_index;
    model_.bodies[root].link = -1;
    // Breadth-first from the root so that every parent precedes its children.
    for (std::size_t k = 0; k < group.bodies.size(); ++k) {
      const int parent = group.bodies[k];
      for (const Edge& edge : edges_[parent]) {
        const int child = edge.other;
        if (model_.bodies[child].group == group_index) continue;
        model_.bodies[child].group = group_index;
        model_.bodies[child].link = static_cast<int>(group.links.size());
        group.links.push_back(makeLink(parent, child, edge.hinge, group_index));
        group.bodies.push_back(child);
      }
    }
    model_.groups.push_back(std::move(group));
  }

  ModelLink makeLink(int parent, int child, int hinge, int group_index) {
    const ModelBody& p = model_.bodies[parent];
    const ModelBody& c = model_.bodies[child];
    const Quat to_parent = conjugate(p.orientation);
    const Quat to_child = conjugate(c.orientation);
    ModelLink link;
    link.body = child;
    link.parent_link = p.link;
    link.hinge = hinge;
    link.rot_parent_to_this = to_child * p.orientation;
    if (hinge < 0) {
      link.parent_com_to_pivot = rotate(to_parent, c.com_position - p.com_position);
      return link;
    }
    ModelHinge& joint = model_.hinges[hinge];
    joint.group = group_index;
    joint.link = c.link;
    joint.body1_is_child = joint.body1 == child;
    // Bullet measures the child's rotation relative to the parent; when the tree runs from
    // body1 to body0 the axis flips so that the angle still means "body1 relative to body0".
    const Vec3 axis = joint.body1_is_child ? joint.axis : -joint.axis;
    link.axis_in_link = rotate(to_child, axis);
    link.parent_com_to_pivot = rotate(to_parent, joint.anchor - p.com_position);
    link.pivot_to_com = rotate(to_child, c.com_position - joint.anchor);
    return link;
  }

  void computeComAndCollisions() {
    const std::size_t n = model_.bodies.size();
    for (const ModelGroup& group : model_.groups)
      if (group.bodies.size() > 1) model_.com_bodies.insert(model_.com_bodies.end(), group.bodies.begin(), group.bodies.end());
    if (model_.com_bodies.empty())
      for (const ModelGroup& group : model_.groups) model_.com_bodies.push_back(group.root_body);
    std::sort(model_.com_bodies.begin(), model_.com_bodies.end());
    Vec3 weighted;
    for (int b : model_.com_bodies) {
      model_.total_mass += model_.bodies[b].mass;
      weighted = weighted + model_.bodies[b].mass * model_.bodies[b].com_position;
    }
    if (model_.total_mass > 0.0) model_.initial_com = (1.0 / model_.total_mass) * weighted;

    // Joined bodies, and bodies of one tree that already touch at the start, never collide.
    model_.collision_excluded.assign(n * n, 0);
    auto exclude = [&](int a, int b) {
      model_.collision_excluded[a * n + b] = 1;
      model_.collision_excluded[b * n + a] = 1;
    };
    for (std::size_t a = 0; a < n; ++a)
      for (const Edge& edge : edges_[a]) exclude(static_cast<int>(a), edge.other);
    for (const ModelGroup& group : model_.groups)
      for (std::size_t i = 0; i < group.bodies.size(); ++i)
        for (std::size_t j = i + 1; j < group.bodies.size(); ++j) {
          const int a = group.bodies[i];
          const int b = group.bodies[j];
          if (shapesOverlap(model_.bodies[a], model_.bodies[b], kTouchingMargin)) exclude(a, b);
        }
  }

  const Project& project_;
  Model model_;
  Diagnostics diagnostics_;
  std::vector<char> usable_hinge_;
  std::vector<char> usable_fixed_;
  std::vector<std::pair<int, int>> fixed_bodies_;
  std::vector<std::vector<Edge>> edges_;
};

}  // namespace

Result<Model> compile(const Project& project) { return Compiler(project).run(); }

}  // namespace gac::sim
