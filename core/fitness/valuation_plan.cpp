#include "core/fitness/valuation_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/util/vec_math.hpp"

namespace gac::fitness {

namespace {

SourceRef taskRef(const char* element) { return SourceRef{"", 0, element}; }

std::string formatTime(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", seconds);
  return buffer;
}

class PlanBuilder {
 public:
  PlanBuilder(const Task& task, const std::vector<std::string>& body_names)
      : task_(task), body_names_(body_names) {}

  Result<ValuationPlan> build() {
    plan_.duration = task_.duration();
    plan_.body_count = body_names_.size();
    copySettings();
    if (task_.com_position_controlled) addPositionGoal(task_.com_position_goal, true);
    for (const auto& goal : task_.body_position_goals) addPositionGoal(goal, false);
    addKeyPoses();
    if (task_.com_velocity_controlled) addVelocityGoal(task_.com_velocity_goal, true);
    for (const auto& goal : task_.body_velocity_goals) addVelocityGoal(goal, false);
    addEnergyWeights();
    addFallCheck();
    addFixedTerms();
    if (diagnostics_.hasErrors()) return Result<ValuationPlan>::failure(diagnostics_);
    return Result<ValuationPlan>(std::move(plan_), diagnostics_);
  }

 private:
  void copySettings() {
    plan_.standard_distance = task_.standard_distance;
    plan_.standard_velocity = task_.standard_velocity;
    plan_.standard_energy = task_.standard_energy;
    plan_.energy_minimised = task_.energy_minimised;
    plan_.penalty_mode = task_.penalty_mode;
    plan_.penalty_check_interval = task_.penalty_check_interval;
    plan_.penalty_per_violation = task_.penalty_per_violation;
  }

  // Resolves a body name (empty or com_goal: the centre of mass) to an index.
  std::optional<std::size_t> resolve(const std::string& name, bool com_goal, const SourceRef& where) {
    if (com_goal || name.empty()) return kCentreOfMass;
    auto found = std::find(body_names_.begin(), body_names_.end(), name);
    if (found == body_names_.end()) {
      diagnostics_.error(where, "unknown body '" + name + "' in the task");
      return std::nullopt;
    }
    return static_cast<std::size_t>(found - body_names_.begin());
  }

  static std::string label(std::size_t body, const std::string& name) {
    return body == kCentreOfMass ? std::string("com") : name;
  }

  void addPositionGoal(const PositionGoal& goal, bool com_goal) {
    auto body = resolve(goal.body, com_goal, goal.source);
    if (!body) return;
    PositionTarget target;
    target.body = *body;
    target.term_name = "position:" + label(*body, goal.body);
    target.time = plan_.duration;
    target.is_final = true;
    target.absolute = goal.absolute;
    target.target = goal.target;
    target.use = goal.use;
    target.tolerance = goal.tolerance;
    PathLimit limit;
    limit.body = *body;
    limit.max_distance = goal.max_distance;
    bool limited = false;
    double* tolerance[3] = {&target.tolerance.x, &target.tolerance.y, &target.tolerance.z};
    bool* during[3] = {&limit.during_motion.x, &limit.during_motion.y, &limit.during_motion.z};
    bool* at_end[3] = {&limit.at_end.x, &limit.at_end.y, &limit.at_end.z};
    for (int axis = 0; axis < 3; ++axis) {
      const double max_distance = component(goal.max_distance, axis);
      if (max_distance <= 0.0) continue;
      if (!component(goal.accurate, axis)) {
        // Not accurate: never checked; anywhere within the limit around the goal is exact.
        *tolerance[axis] = std::max(std::abs(*tolerance[axis]), max_distance);
        continue;
      }
      limited = true;
      (component(goal.control_only_at_end, axis) ? *at_end[axis] : *during[axis]) = true;
      limit.waypoints[axis].push_back({plan_.duration, goal.absolute, component(goal.target, axis)});
    }
    plan_.targets.push_back(std::move(target));
    if (limited) plan_.path_limits.push_back(std::move(limit));
  }

  void addKeyPoses() {
    std::vector<const KeyPose*> poses;
    for (const auto& pose : task_.key_poses) poses.push_back(&pose);
    std::stable_sort(poses.begin(), poses.end(), [](const KeyPose* a, const KeyPose* b) { return a->time < b->time; });
    for (std::size_t index = 0; index < poses.size(); ++index) {
      const KeyPose& pose = *poses[index];
      const bool at_end = std::abs(pose.time - plan_.duration) <= kSameInstant;
      for (const auto& key_target : pose.targets) {
        auto body = resolve(key_target.body, false, pose.source);
        if (!body) continue;
        PositionTarget target;
        target.body = *body;
        target.term_name = "keypose[" + std::to_string(index) + "]@" + formatTime(pose.time) + ":" +
                           label(*body, key_target.body);
        target.time = at_end ? plan_.duration : pose.time;
        target.is_final = at_end;
        target.absolute = key_target.absolute;
        target.target = key_target.position;
        target.use = key_target.use;
        target.tolerance = key_target.tolerance;
        plan_.targets.push_back(target);
        if (!at_end) addWaypoints(target);
      }
    }
  }

  // A key-pose bends the desired path of every limited goal on the same body.
  void addWaypoints(const PositionTarget& target) {
    for (auto& limit : plan_.path_limits) {
      if (limit.body != target.body) continue;
      for (int axis = 0; axis < 3; ++axis) {
        if (!component(target.use, axis) || limit.waypoints[axis].empty()) continue;
        auto& points = limit.waypoints[axis];
        points.insert(points.end() - 1, {target.time, target.absolute, component(target.target, axis)});
      }
    }
  }

  void addVelocityGoal(const VelocityGoal& goal, bool com_goal) {
    auto body = resolve(goal.body, com_goal, goal.source);
    if (!body) return;
    plan_.velocity_targets.push_back({*body, "velocity:" + label(*body, goal.body), goal.velocity, goal.max_difference});
  }

  void addEnergyWeights() {
    plan_.energy_weights.assign(body_names_.size(), 1.0);
    for (const auto& [name, weight] : task_.energy_weights) {
      auto body = resolve(name, false, taskRef("energy_weights"));
      if (!body) continue;
      plan_.energy_weights[*body] = weight;
    }
  }

  void addFallCheck() {
    plan_.end_when_fallen = task_.end_when_fallen;
    plan_.fall_penalty_per_violation = task_.fall_penalty_per_violation;
    for (const auto& requirement : task_.upright) {
      auto body = resolve(requirement.body, false, requirement.source);
      if (!body) continue;
      plan_.upright.push_back({*body, std::cos(requirement.max_tilt_deg * std::numbers::pi / 180.0), requirement.min_height});
    }
    if (task_.only_feet_touch_ground) {
      plan_.may_touch_ground.assign(body_names_.size(), 0);
      for (const auto& name : task_.foot_bodies)
        if (auto body = resolve(name, false, taskRef("foot_bodies"))) plan_.may_touch_ground[*body] = 1;
    }
  }

  void addFixedTerms() {
    for (const auto& target : plan_.targets) plan_.term_names.push_back(target.term_name);
    for (const auto& target : plan_.velocity_targets) plan_.term_names.push_back(target.term_name);
    plan_.path_penalty_term = plan_.term_names.size();
    plan_.term_names.push_back("path_penalty");
    if (!plan_.velocity_targets.empty()) {
      plan_.velocity_penalty_term = plan_.term_names.size();
      plan_.term_names.push_back("velocity_penalty");
    }
    if (task_.checksFalls()) {
      plan_.fall_penalty_term = plan_.term_names.size();
      plan_.term_names.push_back("fall_penalty");
    }
    if (plan_.energy_minimised) {
      plan_.energy_term = plan_.term_names.size();
      plan_.term_names.push_back("energy");
    }
    plan_.blow_up_term = plan_.term_names.size();
    plan_.term_names.push_back("blow_up");
  }

  const Task& task_;
  const std::vector<std::string>& body_names_;
  ValuationPlan plan_;
  Diagnostics diagnostics_;
};

}  // namespace

Result<ValuationPlan> ValuationPlan::compile(const Task& task, const std::vector<std::string>& body_names) {
  return PlanBuilder(task, body_names).build();
}

}  // namespace gac::fitness
