#include "core/sim/compile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/model/genome_layout.hpp"
#include "core/model/validation.hpp"
#include "core/sim/shape_overlap.hpp"
#include "core/util/vec_math.hpp"

namespace gac::sim {

namespace {

// Bodies closer than this (length units) at the start count as touching: they never collide.
constexpr double kTouchingMargin = 0.005;

/// One joint of the tree as seen from a body: the neighbour and the joint that leads there.
struct Edge {
  int other = -1;
  int hinge = -1;  // -1: fixed joint
};

/// Builds the Model of a project that passed validateProject: every rule about the
/// project's values lives there, so nothing here can fail.
class Compiler {
 public:
  explicit Compiler(const Project& project) : project_(project) {}

  Model run() {
    compileScene();
    compileBodies();
    compileHinges();
    compileFixedJoints();
    buildTrees();
    compileTask();
    compileGeneRanges();
    compileController();
    buildGroups();
    findLegFeet();
    computeComAndCollisions();
    return std::move(model_);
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

  void compileScene() {
    model_.scene = project_.scene;
    model_.steps_per_control = controlSteps(project_.scene);
    model_.control_interval = model_.steps_per_control * project_.scene.physics_step;
  }

  void compileBodies() {
    const auto& bodies = project_.structure.bodies;
    model_.structure_offset = project_.evolution.structure_position;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& body = bodies[i];
      ModelBody compiled;
      compiled.name = body.name;
      compiled.shape = body.shape;
      compiled.half_extents = body.half_extents;
      compiled.radius = body.radius;
      compiled.is_static = body.is_static;
      compiled.mass = body.is_static ? 0.0 : body.mass;
      compiled.com_offset = body.com_offset;
      compiled.position = body.position + model_.structure_offset;
      if (body.orientation.angle_deg != 0.0)
        compiled.orientation = quatFromAxisAngle(normalised(body.orientation.axis), radians(body.orientation.angle_deg));
      compiled.com_position = compiled.position + rotate(compiled.orientation, compiled.com_offset);
      compiled.inertia = shapeInertia(body);
      compiled.source = where(body.source, "/structure/bodies/" + std::to_string(i));
      model_.bodies.push_back(compiled);
    }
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

  int bodyIndex(const std::string& name) const { return static_cast<int>(*project_.structure.findBody(name)); }

  void compileHinges() {
    const auto& hinges = project_.structure.hinges;
    for (std::size_t i = 0; i < hinges.size(); ++i) {
      const HingeJoint& hinge = hinges[i];
      ModelHinge compiled;
      compiled.name = hinge.name;
      compiled.source = where(hinge.source, "/structure/hinges/" + std::to_string(i));
      compiled.body0 = bodyIndex(hinge.body0);
      compiled.body1 = bodyIndex(hinge.body1);
      compiled.anchor = hinge.anchor + model_.structure_offset;
      compiled.axis = normalised(hinge.axis);
      compiled.max_force = hinge.max_force;
      if (hinge.isLimited()) {
        compiled.limited = true;
        compiled.limit_low = radians(hinge.limit_low_deg);
        compiled.limit_high = radians(hinge.limit_high_deg);
      }
      model_.hinges.push_back(compiled);
    }
  }

  void compileFixedJoints() {
    for (const FixedJoint& joint : project_.structure.fixed_joints)
      fixed_bodies_.push_back({bodyIndex(joint.body0), bodyIndex(joint.body1)});
  }

  /// Every joint becomes an edge of its character's tree (validation refused loops).
  void buildTrees() {
    edges_.assign(model_.bodies.size(), {});
    auto add = [&](int a, int b, int hinge) {
      edges_[a].push_back({b, hinge});
      edges_[b].push_back({a, hinge});
    };
    for (std::size_t i = 0; i < model_.hinges.size(); ++i)
      add(model_.hinges[i].body0, model_.hinges[i].body1, static_cast<int>(i));
    for (const auto& [body0, body1] : fixed_bodies_) add(body0, body1, -1);
  }

  void compileTask() {
    const Task& task = project_.task;
    double start = 0.0;
    for (const double length_s : task.time_steps) {
      model_.time_steps.push_back(length_s);
      model_.time_step_starts.push_back(start);
      start += length_s;
    }
    model_.duration = start;
    for (const std::string& name : task.controlled_joints) {
      const auto hinge = model_.findHinge(name);
      model_.hinges[*hinge].controlled = static_cast<int>(model_.controlled_hinges.size());
      model_.controlled_hinges.push_back(*hinge);
    }
    model_.is_foot.assign(model_.bodies.size(), 0);
    for (const std::string& foot : task.foot_bodies) model_.is_foot[*model_.findBody(foot)] = 1;
  }

  /// The genome layout and the gait controller's ranges, body and signals.
  void compileController() {
    const ControllerSettings& controller = project_.task.controller;
    model_.layout = genomeLayout(project_.task);
    model_.controller = controller;
    if (controller.kind != ControllerKind::Gait) return;
    model_.shared_frequency_range = project_.evolution.ga.gene_ranges.frequency_rad_per_s;
    for (std::size_t j = 0; j < model_.controlled_hinges.size(); ++j) {
      const ModelHinge& hinge = model_.hinges[model_.controlled_hinges[j]];
      // The offset spans the joint's range of motion (the start pose is angle 0).
      model_.offset_ranges.push_back(hinge.limited ? GeneRange{hinge.limit_low, hinge.limit_high}
                                                   : GeneRange{-model_.gene_ranges[j][0].max, model_.gene_ranges[j][0].max});
    }
    const BalanceFeedback& balance = controller.balance;
    if (balance.body.empty()) return;
    model_.balance_body = *model_.findBody(balance.body);
    model_.balance_signals = balance.signals;
    model_.max_balance_gain = balance.max_gain;
  }

  /// One joint's ranges in radians.
  static JointGeneRanges convertRanges(const SinusoidRanges& ranges) {
    return {GeneRange{radians(ranges.amplitude_deg.min), radians(ranges.amplitude_deg.max)},
            ranges.frequency_rad_per_s,
            GeneRange{radians(ranges.phase_deg.min), radians(ranges.phase_deg.max)}};
  }

  void compileGeneRanges() {
    const GaSettings& ga = project_.evolution.ga;
    for (int hinge : model_.controlled_hinges) {
      const auto found = ga.joint_gene_ranges.find(model_.hinges[hinge].name);
      model_.gene_ranges.push_back(convertRanges(found == ga.joint_gene_ranges.end() ? ga.gene_ranges : found->second));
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

  /// Per controlled joint, its leg's foot: the joint splits its character in two, and the
  /// lighter side (the limb, whichever body is the root) must hold exactly one foot.
  void findLegFeet() {
    auto mass = [&](const std::vector<int>& bodies) {
      double sum = 0.0;
      for (int body : bodies) sum += model_.bodies[static_cast<std::size_t>(body)].mass;
      return sum;
    };
    for (int hinge : model_.controlled_hinges) {
      const ModelHinge& joint = model_.hinges[static_cast<std::size_t>(hinge)];
      const std::vector<int> side1 = bodiesBeyond(joint.body1, hinge);
      const std::vector<int> side0 = bodiesBeyond(joint.body0, hinge);
      const std::vector<int>& limb = mass(side1) <= mass(side0) ? side1 : side0;
      std::vector<int> feet;
      for (int body : limb)
        if (model_.is_foot[static_cast<std::size_t>(body)]) feet.push_back(body);
      model_.leg_foot.push_back(feet.size() == 1 ? feet.front() : -1);
    }
  }

  /// The bodies reached from `start` through the joints (fixed ones too), never through hinge `cut`.
  std::vector<int> bodiesBeyond(int start, int cut) const {
    std::vector<int> reached{start};
    std::vector<char> seen(model_.bodies.size(), 0);
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t k = 0; k < reached.size(); ++k)
      for (const Edge& edge : edges_[static_cast<std::size_t>(reached[k])])
        if (edge.hinge != cut && !seen[static_cast<std::size_t>(edge.other)]) {
          seen[static_cast<std::size_t>(edge.other)] = 1;
          reached.push_back(edge.other);
        }
    return reached;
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
  std::vector<std::pair<int, int>> fixed_bodies_;
  std::vector<std::vector<Edge>> edges_;
};

}  // namespace

Result<Model> compile(const Project& project) {
  Diagnostics problems = validateProject(project);
  if (problems.hasErrors()) return Result<Model>::failure(std::move(problems));
  return Result<Model>(Compiler(project).run());
}

}  // namespace gac::sim
