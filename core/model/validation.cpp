#include "core/model/validation.hpp"

#include "core/model/genome_layout.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/model/settings_validation.hpp"
#include "core/model/start_overlap.hpp"
#include "core/util/disjoint_sets.hpp"
#include "core/util/json_pointer.hpp"
#include "core/util/number_format.hpp"

namespace gac {

namespace {

std::string quoted(const std::string& name) { return "\"" + name + "\""; }

std::string indexed(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

class ProjectValidator {
 public:
  ProjectValidator(const Project& project, const SourceIndex& sources) : project_(project), sources_(sources) {}

  Diagnostics run() {
    checkBodies();
    checkJoints();
    checkStartOverlaps();
    checkTask();
    checkController();
    checkEvolution();
    checkScene();
    checkView();
    return std::move(diagnostics_);
  }

 private:
  // --- where a problem is reported -------------------------------------------------
  SourceRef where(const std::string& path, const SourceRef& element_source = {}) const {
    for (std::string probe = path;; probe.erase(probe.rfind('/'))) {
      if (auto found = sources_.find(probe); found != sources_.end()) return found->second;
      if (probe.empty()) break;
    }
    if (!element_source.file.empty() || element_source.line != 0) return element_source;
    return SourceRef{"", 0, path};
  }
  void error(const std::string& path, const SourceRef& element_source, std::string message) {
    diagnostics_.error(where(path, element_source), std::move(message));
  }
  void warning(const std::string& path, const SourceRef& element_source, std::string message) {
    diagnostics_.warning(where(path, element_source), std::move(message));
  }

  // --- value checks, each naming `what` ----------------------------------------------
  bool finite(double value, const std::string& path, const SourceRef& source, const std::string& what) {
    if (std::isfinite(value)) return true;
    error(path, source, what + " must be a finite number, got " + formatNumber(value));
    return false;
  }
  bool finite(const Vec3& v, const std::string& path, const SourceRef& source, const std::string& what) {
    if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) return true;
    error(path, source,
          what + " must be finite numbers, got (" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " +
              formatNumber(v.z) + ")");
    return false;
  }
  void positive(double value, const std::string& path, const SourceRef& source, const std::string& what) {
    if (finite(value, path, source, what) && value <= 0.0)
      error(path, source, what + " must be positive, got " + formatNumber(value));
  }
  // A physics step: in (0, kMaxPhysicsStep] seconds.
  bool physicsStep(double step, const std::string& path, const std::string& what) {
    if (!finite(step, path, {}, what)) return false;
    if (step > 0.0 && step <= kMaxPhysicsStep) return true;
    error(path, {}, what + " must be in (0, " + formatNumber(kMaxPhysicsStep) + "] seconds, got " + formatNumber(step));
    return false;
  }
  void nonNegative(double value, const std::string& path, const SourceRef& source, const std::string& what) {
    if (finite(value, path, source, what) && value < 0.0)
      error(path, source, what + " must not be negative, got " + formatNumber(value));
  }
  void nonNegative(const Vec3& v, const std::string& path, const SourceRef& source, const std::string& what) {
    if (finite(v, path, source, what) && (v.x < 0.0 || v.y < 0.0 || v.z < 0.0))
      error(path, source,
            what + " must not be negative, got (" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " +
                formatNumber(v.z) + ")");
  }
  void atLeast(long long value, long long minimum, const std::string& path, const std::string& what) {
    if (value < minimum) error(path, {}, what + " must be at least " + std::to_string(minimum) + ", got " + std::to_string(value));
  }

  bool hasBody(const std::string& name) const { return project_.structure.findBody(name).has_value(); }

  // --- structure ---------------------------------------------------------------------
  void checkBodies() {
    std::set<std::string> seen;
    const auto& bodies = project_.structure.bodies;
    if (bodies.empty()) warning("/structure/bodies", {}, "the structure has no bodies");
    else if (std::all_of(bodies.begin(), bodies.end(), [](const Body& body) { return body.is_static; }))
      warning("/structure/bodies", {}, "the structure has no dynamic body: nothing will move");
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Body& body = bodies[i];
      const std::string path = indexed("/structure/bodies", i);
      const std::string what = "body " + quoted(body.name);
      if (body.name.empty()) error(path + "/name", body.source, "body " + std::to_string(i + 1) + " has no name");
      else if (!seen.insert(body.name).second) error(path + "/name", body.source, "duplicate body name " + quoted(body.name));

      for (float c : {body.colour.r, body.colour.g, body.colour.b})
        if (!std::isfinite(c) || c < 0.0f || c > 1.0f) {
          error(path + "/colour", body.source, what + ": colour components must lie in [0, 1]");
          break;
        }
      finite(body.position, path + "/position", body.source, what + ": position");
      finite(body.com_offset, path + "/com_offset", body.source, what + ": COM offset");
      const std::string orientation = path + "/orientation";
      if (finite(body.orientation.angle_deg, orientation + "/angle_deg", body.source, what + ": orientation angle") &&
          finite(body.orientation.axis, orientation + "/axis", body.source, what + ": orientation axis") &&
          body.orientation.angle_deg != 0.0 && isZero(body.orientation.axis))
        error(orientation + "/axis", body.source, what + ": orientation axis has zero length");

      if (body.is_static) nonNegative(body.mass, path + "/mass", body.source, what + ": mass");
      else positive(body.mass, path + "/mass", body.source, what + ": mass");
      if (body.shape == BodyShape::Box) {
        const Vec3& h = body.half_extents;
        if (finite(h, path + "/half_extents", body.source, what + ": half-extents") && (h.x <= 0 || h.y <= 0 || h.z <= 0))
          error(path + "/half_extents", body.source,
                what + ": size must be positive, got (" + formatNumber(h.x) + ", " + formatNumber(h.y) + ", " +
                    formatNumber(h.z) + ")");
      } else {
        positive(body.radius, path + "/radius", body.source, what + ": radius");
      }
    }
  }

  /// Too short to normalise: the compiler normalises orientation and hinge axes.
  static bool isZero(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z) <= 1e-9; }

  /// Checks one joint's two body names; true when both name distinct existing bodies.
  bool checkJointBodies(const std::string& what, const std::string& body0, const std::string& body1,
                        const std::string& path, const SourceRef& source) {
    bool good = true;
    for (const auto& [key, name] : {std::pair{"/body0", &body0}, std::pair{"/body1", &body1}}) {
      if (name->empty()) {
        error(path + key, source, what + ": " + std::string(key + 1) + " names no body");
        good = false;
      } else if (!hasBody(*name)) {
        error(path + key, source, what + ": no body named " + quoted(*name));
        good = false;
      }
    }
    if (good && body0 == body1) {
      error(path + "/body1", source, what + " joins body " + quoted(body0) + " to itself");
      good = false;
    }
    if (!good) return false;
    for (const auto& [key, name] : {std::pair{"/body0", &body0}, std::pair{"/body1", &body1}})
      if (project_.structure.bodies[*project_.structure.findBody(*name)].is_static) {
        error(path + key, source,
              what + ": static body " + quoted(*name) +
                  " cannot be part of a character (make it dynamic or remove the joint)");
        good = false;
      }
    return good;
  }

  void checkJoints() {
    const Structure& structure = project_.structure;
    DisjointSets groups(structure.bodies.size());
    std::set<std::string> names;
    auto joinBodies = [&](const std::string& what, const std::string& body0, const std::string& body1,
                          const std::string& path, const SourceRef& source) {
      if (!checkJointBodies(what, body0, body1, path, source)) return;
      if (!groups.join(*structure.findBody(body0), *structure.findBody(body1)))
        error(path, source,
              what + " closes a loop: " + quoted(body0) + " and " + quoted(body1) +
                  " are already connected through other joints");
    };
    for (std::size_t i = 0; i < structure.hinges.size(); ++i) {
      const HingeJoint& hinge = structure.hinges[i];
      const std::string path = indexed("/structure/hinges", i);
      const std::string what = "joint " + quoted(hinge.name);
      if (hinge.name.empty()) error(path + "/name", hinge.source, "revolute joint " + std::to_string(i + 1) + " has no name");
      else if (!names.insert(hinge.name).second) error(path + "/name", hinge.source, "duplicate joint name " + quoted(hinge.name));
      joinBodies(what, hinge.body0, hinge.body1, path, hinge.source);
      finite(hinge.anchor, path + "/anchor", hinge.source, what + ": anchor");
      if (finite(hinge.axis, path + "/axis", hinge.source, what + ": axis") && isZero(hinge.axis))
        error(path + "/axis", hinge.source, what + ": axis has zero length");
      const bool limits_finite =
          finite(hinge.limit_low_deg, path + "/limit_low_deg", hinge.source, what + ": low limit") &&
          finite(hinge.limit_high_deg, path + "/limit_high_deg", hinge.source, what + ": high limit");
      if (limits_finite && hinge.limit_low_deg > hinge.limit_high_deg)
        error(path + "/limit_low_deg", hinge.source,
              what + ": low limit " + formatNumber(hinge.limit_low_deg) + " is above high limit " +
                  formatNumber(hinge.limit_high_deg));
      else if (limits_finite && hinge.isLimited() && (hinge.limit_low_deg > 0.0 || hinge.limit_high_deg < 0.0))
        warning(path + "/limit_low_deg", hinge.source,
                what + ": the initial pose (angle 0) is outside the limits [" + formatNumber(hinge.limit_low_deg) +
                    ", " + formatNumber(hinge.limit_high_deg) +
                    "] degrees; the limit pushes the joint in at the start");
      positive(hinge.max_force, path + "/max_force", hinge.source, what + ": max force");
    }
    for (std::size_t i = 0; i < structure.fixed_joints.size(); ++i) {
      const FixedJoint& joint = structure.fixed_joints[i];
      const std::string path = indexed("/structure/fixed_joints", i);
      const std::string what =
          joint.name.empty() ? "fixed joint " + std::to_string(i + 1) : "fixed joint " + quoted(joint.name);
      if (!joint.name.empty() && !names.insert(joint.name).second)
        error(path + "/name", joint.source, "duplicate joint name " + quoted(joint.name));
      joinBodies(what, joint.body0, joint.body1, path, joint.source);
    }
  }

  /// Warnings, not errors: the project still opens and runs, but the physics throws such a body.
  void checkStartOverlaps() {
    const auto& bodies = project_.structure.bodies;
    for (const StartOverlap& overlap : findStartOverlaps(project_)) {
      const Body& body = bodies[overlap.body];
      const std::string path = indexed("/structure/bodies", overlap.body) + "/position";
      const std::string what = "body " + quoted(body.name);
      const std::string depth = formatNumber(std::round(overlap.depth * 1000.0) / 1000.0);
      if (!overlap.other)
        warning(path, body.source,
                what + " starts " + depth + " inside the ground (its lowest point is at y = -" + depth +
                    "): the physics will throw it out; lift it above y = 0");
      else
        warning(path, body.source,
                what + " starts " + depth + " inside body " + quoted(bodies[*overlap.other].name) +
                    ", which no joint connects it to: the physics will push them apart; move one of them");
    }
  }

  // --- task --------------------------------------------------------------------------
  void checkTask() {
    const Task& task = project_.task;
    if (task.time_steps.empty()) error("/task/time_steps", {}, "there must be at least one time step");
    for (std::size_t i = 0; i < task.time_steps.size(); ++i)
      positive(task.time_steps[i], indexed("/task/time_steps", i), {}, "time step " + std::to_string(i + 1) + " duration");
    positive(task.standard_distance, "/task/standard_distance", {}, "standardizing distance");
    positive(task.standard_velocity, "/task/standard_velocity", {}, "standardizing velocity");
    positive(task.standard_energy, "/task/standard_energy", {}, "standardizing energy");
    checkControlledJoints();

    if (task.com_position_controlled || !(task.com_position_goal == PositionGoal{}))
      checkPositionGoal(task.com_position_goal, "/task/com_position_goal", "COM position goal", false);
    for (std::size_t i = 0; i < task.body_position_goals.size(); ++i) {
      const PositionGoal& goal = task.body_position_goals[i];
      checkPositionGoal(goal, indexed("/task/body_position_goals", i), "position goal of body " + quoted(goal.body), true);
    }
    if (task.com_velocity_controlled || !(task.com_velocity_goal == VelocityGoal{}))
      checkVelocityGoal(task.com_velocity_goal, "/task/com_velocity_goal", "COM velocity goal", false);
    for (std::size_t i = 0; i < task.body_velocity_goals.size(); ++i) {
      const VelocityGoal& goal = task.body_velocity_goals[i];
      checkVelocityGoal(goal, indexed("/task/body_velocity_goals", i), "velocity goal of body " + quoted(goal.body), true);
    }
    for (const auto& [body, weight] : task.energy_weights) {
      const std::string path = "/task/energy_weights/" + jsonPointerToken(body);
      if (!hasBody(body)) error(path, {}, "energy weight names a missing body " + quoted(body));
      nonNegative(weight, path, {}, "energy weight of body " + quoted(body));
    }
    std::set<std::string> feet;
    for (std::size_t i = 0; i < task.foot_bodies.size(); ++i) {
      const std::string& body = task.foot_bodies[i];
      const std::string path = indexed("/task/foot_bodies", i);
      if (!hasBody(body)) error(path, {}, "foot body names a missing body " + quoted(body));
      else if (!feet.insert(body).second) error(path, {}, "body " + quoted(body) + " is listed as a foot twice");
    }
    checkKeyPoses();
    checkFallCheck();
    positive(task.penalty_check_interval, "/task/penalty_check_interval", {}, "penalty check interval");
    nonNegative(task.penalty_per_violation, "/task/penalty_per_violation", {}, "penalty per violation");
    nonNegative(task.fall_penalty_per_violation, "/task/fall_penalty_per_violation", {}, "fall penalty per violation");
  }

  void checkFallCheck() {
    const Task& task = project_.task;
    for (std::size_t i = 0; i < task.upright.size(); ++i) {
      const UprightRequirement& requirement = task.upright[i];
      const std::string path = indexed("/task/upright", i);
      if (!hasBody(requirement.body)) error(path + "/body", {}, "upright requirement names a missing body " + quoted(requirement.body));
      if (!(requirement.max_tilt_deg > 0.0 && requirement.max_tilt_deg <= 180.0))
        error(path + "/max_tilt_deg", {}, "upright requirement's max tilt must be in (0, 180] degrees");
      nonNegative(requirement.min_height, path + "/min_height", {}, "upright requirement's min height");
    }
    if (task.only_feet_touch_ground && task.foot_bodies.empty())
      error("/task/only_feet_touch_ground", {}, "only feet may touch the ground, but no body is a foot (foot_bodies is empty)");
    if (task.end_when_fallen && !task.checksFalls())
      warning("/task/end_when_fallen", {}, "end when fallen has no effect without an upright requirement or only feet touching the ground");
  }

  void checkControlledJoints() {
    const Task& task = project_.task;
    const Structure& structure = project_.structure;
    std::set<std::string> seen;
    if (task.controlled_joints.empty() && !structure.hinges.empty())
      warning("/task/controlled_joints", {}, "no joint is controlled, so there is nothing to evolve");
    for (std::size_t i = 0; i < task.controlled_joints.size(); ++i) {
      const std::string& name = task.controlled_joints[i];
      const std::string path = indexed("/task/controlled_joints", i);
      if (!seen.insert(name).second) error(path, {}, "joint " + quoted(name) + " is controlled twice");
      else if (structure.findHinge(name)) continue;
      else if (std::any_of(structure.fixed_joints.begin(), structure.fixed_joints.end(),
                           [&](const FixedJoint& joint) { return joint.name == name; }))
        error(path, {}, "controlled joint " + quoted(name) + " is a fixed joint, not a revolute joint");
      else
        error(path, {}, "controlled joint " + quoted(name) + " names no revolute joint of the structure");
    }
  }

  void checkGoalBody(const std::string& body, const std::string& path, const SourceRef& source, const std::string& kind) {
    if (body.empty()) error(path + "/body", source, kind + " names no body");
    else if (!hasBody(body)) error(path + "/body", source, kind + " names a missing body " + quoted(body));
  }

  void checkPositionGoal(const PositionGoal& goal, const std::string& path, const std::string& what, bool needs_body) {
    if (needs_body) checkGoalBody(goal.body, path, goal.source, "position goal");
    finite(goal.target, path + "/target", goal.source, what + ": target");
    nonNegative(goal.max_distance, path + "/max_distance", goal.source, what + ": max distance accepted");
    nonNegative(goal.tolerance, path + "/tolerance", goal.source, what + ": tolerance");
  }

  void checkVelocityGoal(const VelocityGoal& goal, const std::string& path, const std::string& what, bool needs_body) {
    if (needs_body) checkGoalBody(goal.body, path, goal.source, "velocity goal");
    finite(goal.velocity, path + "/velocity", goal.source, what + ": desired velocity");
    nonNegative(goal.max_difference, path + "/max_difference", goal.source, what + ": max velocity difference accepted");
  }

  void checkKeyPoses() {
    const Task& task = project_.task;
    const double duration = task.duration();
    for (std::size_t i = 0; i < task.key_poses.size(); ++i) {
      const KeyPose& pose = task.key_poses[i];
      const std::string path = indexed("/task/key_poses", i);
      const std::string what = "key-pose " + std::to_string(i + 1);
      if (finite(pose.time, path + "/time", pose.source, what + ": time")) {
        if (!(pose.time > kSameInstant) || pose.time > duration + kSameInstant)
          error(path + "/time", pose.source,
                what + ": time " + formatNumber(pose.time) + " s is outside (0, " + formatNumber(duration) +
                    "] s, the animation's duration");
        else if (i > 0 && pose.time <= task.key_poses[i - 1].time)
          error(path + "/time", pose.source,
                what + ": time " + formatNumber(pose.time) + " s does not come after the previous key-pose's " +
                    formatNumber(task.key_poses[i - 1].time) + " s");
      }
      if (pose.targets.empty()) warning(path + "/targets", pose.source, what + " has no targets");
      for (std::size_t t = 0; t < pose.targets.size(); ++t) {
        const KeyPoseTarget& target = pose.targets[t];
        const std::string target_path = indexed(path + "/targets", t);
        const std::string target_what = what + " target " + (target.body.empty() ? "COM" : quoted(target.body));
        if (!target.body.empty() && !hasBody(target.body))
          error(target_path + "/body", pose.source, what + " names a missing body " + quoted(target.body));
        finite(target.position, target_path + "/position", pose.source, target_what + ": position");
        nonNegative(target.tolerance, target_path + "/tolerance", pose.source, target_what + ": tolerance");
      }
    }
  }

  // --- evolution settings ----------------------------------------------------------------
  void checkEvolution() {
    const EvolutionSettings& evolution = project_.evolution;
    finite(evolution.camera.position, "/evolution/camera/position", {}, "camera position");
    finite(evolution.camera.roll_deg, "/evolution/camera/roll_deg", {}, "camera roll");
    finite(evolution.camera.pitch_deg, "/evolution/camera/pitch_deg", {}, "camera pitch");
    finite(evolution.camera.yaw_deg, "/evolution/camera/yaw_deg", {}, "camera yaw");
    finite(evolution.structure_position, "/evolution/structure_position", {}, "structure position");
    checkGa(evolution.ga);
    checkAnimationGenome(evolution.animation_genome);
  }

  void checkAnimationGenome(const std::vector<double>& genome) {
    if (genome.empty()) return;
    const std::string path = "/evolution/animation_genome";
    const std::size_t genome_length = project_.task.genomeLength();
    // A warning, not an error: after the task changes, the document must still open.
    if (genome.size() != genome_length) {
      warning(path, {},
            "the kept animation has " + std::to_string(genome.size()) + " genes but the task needs " +
                std::to_string(genome_length) + " (" + describeGenomeLength(project_.task) +
                "); it is not played: keep a new one");
      return;
    }
    for (std::size_t i = 0; i < genome.size(); ++i)
      if (!(genome[i] >= 0.0 && genome[i] <= 1.0))
        error(path + "/" + std::to_string(i), {}, "gene " + std::to_string(i) + " of the kept animation must be in [0, 1], got " +
                                                      formatNumber(genome[i]));
  }

  void checkGa(const GaSettings& ga) {
    const std::string base = "/evolution/ga/";
    const std::size_t genome_length = project_.task.genomeLength();
    if (ga.genotype_dimension > 0 && static_cast<std::size_t>(ga.genotype_dimension) != genome_length)
      error(base + "genotype_dimension", {},
            "genotype_dimension is " + std::to_string(ga.genotype_dimension) + " but the task needs " +
                std::to_string(genome_length) + " (" + describeGenomeLength(project_.task) + ")");
    for (const SettingProblem& problem : gaSettingsProblems(ga)) error(problem.path, {}, problem.message);
    for (const auto& [joint, ranges] : ga.joint_gene_ranges) {
      const std::string path = base + "joint_gene_ranges/" + jsonPointerToken(joint);
      if (!project_.structure.findHinge(joint)) error(path, {}, "gene ranges name a missing revolute joint " + quoted(joint));
      else if (!isControlled(joint))
        warning(path, {}, "gene ranges for " + quoted(joint) + ", which is not a controlled joint, are not used");
    }
  }

  bool isControlled(const std::string& joint) const {
    const auto& controlled = project_.task.controlled_joints;
    return std::find(controlled.begin(), controlled.end(), joint) != controlled.end();
  }

  // --- the gait controller (the thesis controller has no settings) ------------------------
  void checkController() {
    const ControllerSettings& controller = project_.task.controller;
    if (controller.kind != ControllerKind::Gait) return;
    const std::string base = "/task/controller";
    nonNegative(controller.tracking_gain, base + "/tracking_gain", {}, "tracking gain");
    nonNegative(controller.ramp_seconds, base + "/ramp_seconds", {}, "ramp time");
    for (std::size_t i = 0; i < controller.mirrored.size(); ++i) {
      const MirroredJoints& pair = controller.mirrored[i];
      const std::string path = indexed(base + "/mirrored", i);
      for (const auto& [key, name] : {std::pair{"/left", &pair.left}, std::pair{"/right", &pair.right}}) {
        if (!project_.structure.findHinge(*name))
          error(path + key, {}, "mirrored joint " + quoted(*name) + " names no revolute joint of the structure");
        else if (!isControlled(*name))
          warning(path + key, {}, "mirrored joint " + quoted(*name) + " is not controlled; the pair is ignored");
      }
      if (pair.left == pair.right)
        error(path + "/right", {}, "a joint cannot mirror itself (" + quoted(pair.left) + ")");
    }
    checkMirroredGeneRanges();
    const BalanceFeedback& balance = controller.balance;
    if (balance.body.empty()) return;
    const auto body = project_.structure.findBody(balance.body);
    if (!body || project_.structure.bodies[*body].is_static)
      error(base + "/balance/body", {}, "balance body " + quoted(balance.body) + " is not a moving body");
    positive(balance.max_gain, base + "/balance/max_gain", {}, "the largest balance gain");
    finite(balance.forward_speed, base + "/balance/forward_speed", {}, "the forward speed");
  }

  /// A mirrored joint moves with its driver's genes, so ranges of its own are not used.
  void checkMirroredGeneRanges() {
    const GenomeLayout layout = genomeLayout(project_.task);
    const auto& joints = project_.task.controlled_joints;
    const GaSettings& ga = project_.evolution.ga;
    auto rangesOf = [&](const std::string& joint) {
      const auto found = ga.joint_gene_ranges.find(joint);
      return found == ga.joint_gene_ranges.end() ? ga.gene_ranges : found->second;
    };
    for (std::size_t j = 0; j < layout.joints && j < joints.size(); ++j) {
      if (!layout.mirrored[j]) continue;
      const std::string& driver = joints[layout.driver_joint[layout.driver_of[j]]];
      if (!(rangesOf(joints[j]) == rangesOf(driver)))
        warning(
            "/task/controller/mirrored", {},
            "mirrored joint " + quoted(joints[j]) + " has gene ranges of its own; it uses those of " + quoted(driver));
    }
  }

  // --- scene and view ----------------------------------------------------------------------
  void checkScene() {
    const Scene& scene = project_.scene;
    finite(scene.gravity, "/scene/gravity", {}, "gravity");
    nonNegative(scene.ground_static_friction, "/scene/ground_static_friction", {}, "ground static friction");
    nonNegative(scene.ground_dynamic_friction, "/scene/ground_dynamic_friction", {}, "ground dynamic friction");
    if (finite(scene.ground_restitution, "/scene/ground_restitution", {}, "ground restitution") &&
        (scene.ground_restitution < 0.0 || scene.ground_restitution > 1.0))
      error("/scene/ground_restitution", {},
            "ground restitution must lie in [0, 1], got " + formatNumber(scene.ground_restitution));
    const bool step_valid = physicsStep(scene.physics_step, "/scene/physics_step", "physics step");
    if (scene.robust_steps.size() > kMaxRobustSteps)
      error("/scene/robust_steps", {},
            "at most " + std::to_string(kMaxRobustSteps) + " robust steps (each one more simulation per genome), got " +
                std::to_string(scene.robust_steps.size()));
    for (std::size_t i = 0; i < scene.robust_steps.size(); ++i)
      physicsStep(scene.robust_steps[i], "/scene/robust_steps/" + std::to_string(i), "robust step");
    positive(scene.control_interval, "/scene/control_interval", {}, "control interval");
    if (step_valid && std::isfinite(scene.control_interval) && scene.control_interval > 0.0) {
      const int steps = controlSteps(scene);
      if (scene.control_interval < scene.physics_step)
        warning("/scene/control_interval", {},
                "control interval " + formatNumber(scene.control_interval) + " s is shorter than the physics step " +
                    formatNumber(scene.physics_step) + " s; the controller acts every step");
      else if (std::abs(scene.control_interval / scene.physics_step - steps) > 1e-6 * steps)
        warning("/scene/control_interval", {},
                "control interval " + formatNumber(scene.control_interval) +
                    " s is not a whole number of physics steps; using " + std::to_string(steps) + " steps (" +
                    formatNumber(steps * scene.physics_step) + " s)");
    }
    if (scene.solver_iterations < 1 || scene.solver_iterations > kMaxSolverIterations)
      error("/scene/solver_iterations", {},
            "solver iterations must be in [1, " + std::to_string(kMaxSolverIterations) + "], got " +
                std::to_string(scene.solver_iterations));
    positive(scene.playback_rate, "/scene/playback_rate", {}, "playback rate");
    positive(scene.blow_up_speed, "/scene/blow_up_speed", {}, "blow-up speed");
  }

  void checkView() {
    const EditorView& view = project_.view;
    finite(view.orbit_target, "/view/orbit_target", {}, "view orbit target");
    positive(view.orbit_distance, "/view/orbit_distance", {}, "view orbit distance");
    finite(view.orbit_yaw_deg, "/view/orbit_yaw_deg", {}, "view yaw");
    finite(view.orbit_pitch_deg, "/view/orbit_pitch_deg", {}, "view pitch");
  }

  const Project& project_;
  const SourceIndex& sources_;
  Diagnostics diagnostics_;
};

}  // namespace

Diagnostics validateProject(const Project& project) { return validateProject(project, SourceIndex{}); }

Diagnostics validateProject(const Project& project, const SourceIndex& sources) {
  return ProjectValidator(project, sources).run();
}

}  // namespace gac
