// Writes a Project in the native JSON format (docs/file-formats.md). Every field is
// written, so a file states the whole project; short arrays stay on one line.

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/number_format.hpp"

namespace gac::io {

namespace {

using Json = nlohmann::ordered_json;

Json toJson(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json toJson(const AxisFlags& f) { return Json::array({f.x, f.y, f.z}); }
/// Colour components as the shortest decimals of the floats, so 0.7f is written "0.7".
Json toJson(const Colour& c) {
  auto component = [](float value) { return *parseNumber(formatNumber(value)); };
  return Json::array({component(c.r), component(c.g), component(c.b)});
}
Json toJson(const GeneRange& range) { return Json{{"min", range.min}, {"max", range.max}}; }
Json toJson(const SinusoidRanges& ranges) {
  return Json{{"amplitude_deg", toJson(ranges.amplitude_deg)},
              {"frequency_rad_per_s", toJson(ranges.frequency_rad_per_s)},
              {"phase_deg", toJson(ranges.phase_deg)}};
}
Json text(std::string_view value) { return std::string(value); }

Json toJson(const Body& body) {
  return Json{{"name", body.name},
              {"material", body.material},
              {"colour", toJson(body.colour)},
              {"shape", text(toString(body.shape))},
              {"position", toJson(body.position)},
              {"orientation", Json{{"angle_deg", body.orientation.angle_deg}, {"axis", toJson(body.orientation.axis)}}},
              {"com_offset", toJson(body.com_offset)},
              {"mass", body.mass},
              {"half_extents", toJson(body.half_extents)},
              {"radius", body.radius},
              {"is_static", body.is_static}};
}

Json toJson(const HingeJoint& hinge) {
  return Json{{"name", hinge.name},
              {"body0", hinge.body0},
              {"body1", hinge.body1},
              {"anchor", toJson(hinge.anchor)},
              {"axis", toJson(hinge.axis)},
              {"limit_low_deg", hinge.limit_low_deg},
              {"limit_high_deg", hinge.limit_high_deg},
              {"max_force", hinge.max_force}};
}

Json toJson(const FixedJoint& joint) {
  return Json{{"name", joint.name}, {"body0", joint.body0}, {"body1", joint.body1}};
}

Json toJson(const PositionGoal& goal, bool with_body) {
  Json json = Json::object();
  if (with_body) json["body"] = goal.body;
  json["absolute"] = goal.absolute;
  json["target"] = toJson(goal.target);
  json["use"] = toJson(goal.use);
  json["max_distance"] = toJson(goal.max_distance);
  json["control_only_at_end"] = toJson(goal.control_only_at_end);
  json["accurate"] = toJson(goal.accurate);
  json["tolerance"] = toJson(goal.tolerance);
  return json;
}

Json toJson(const VelocityGoal& goal, bool with_body) {
  Json json = Json::object();
  if (with_body) json["body"] = goal.body;
  json["velocity"] = toJson(goal.velocity);
  json["max_difference"] = toJson(goal.max_difference);
  return json;
}

Json toJson(const KeyPose& pose) {
  Json targets = Json::array();
  for (const KeyPoseTarget& target : pose.targets)
    targets.push_back(Json{{"body", target.body},
                           {"absolute", target.absolute},
                           {"position", toJson(target.position)},
                           {"use", toJson(target.use)},
                           {"tolerance", toJson(target.tolerance)}});
  return Json{{"time", pose.time}, {"targets", targets}};
}

template <typename Items>
Json arrayOf(const Items& items) {
  Json array = Json::array();
  for (const auto& item : items) array.push_back(toJson(item));
  return array;
}

Json toJson(const ControllerSettings& controller) {
  Json mirrored = Json::array();
  for (const auto& pair : controller.mirrored) mirrored.push_back(Json{{"left", pair.left}, {"right", pair.right}});
  Json signals = Json::array();
  for (BalanceSignal signal : controller.balance.signals) signals.push_back(text(toString(signal)));
  return Json{{"kind", text(toString(controller.kind))},
              {"tracking_gain", controller.tracking_gain},
              {"ramp_seconds", controller.ramp_seconds},
              {"mirrored", mirrored},
              {"balance", Json{{"body", controller.balance.body},
                               {"signals", signals},
                               {"max_gain", controller.balance.max_gain},
                               {"forward_speed", controller.balance.forward_speed},
                               {"by_leg", controller.balance.by_leg}}}};
}

Json toJson(const Task& task) {
  Json position_goals = Json::array();
  for (const auto& goal : task.body_position_goals) position_goals.push_back(toJson(goal, true));
  Json velocity_goals = Json::array();
  for (const auto& goal : task.body_velocity_goals) velocity_goals.push_back(toJson(goal, true));
  Json weights = Json::object();
  for (const auto& [body, weight] : task.energy_weights) weights[body] = weight;
  Json upright = Json::array();
  for (const auto& requirement : task.upright)
    upright.push_back(Json{{"body", requirement.body},
                           {"max_tilt_deg", requirement.max_tilt_deg},
                           {"min_height", requirement.min_height}});
  return Json{{"time_steps", task.time_steps},
              {"standard_distance", task.standard_distance},
              {"standard_velocity", task.standard_velocity},
              {"standard_energy", task.standard_energy},
              {"controlled_joints", task.controlled_joints},
              {"controller", toJson(task.controller)},
              {"com_position_controlled", task.com_position_controlled},
              {"com_position_goal", toJson(task.com_position_goal, false)},
              {"body_position_goals", position_goals},
              {"com_velocity_controlled", task.com_velocity_controlled},
              {"com_velocity_goal", toJson(task.com_velocity_goal, false)},
              {"body_velocity_goals", velocity_goals},
              {"energy_minimised", task.energy_minimised},
              {"energy_weights", weights},
              {"foot_bodies", task.foot_bodies},
              {"key_poses", arrayOf(task.key_poses)},
              {"penalty_mode", text(toString(task.penalty_mode))},
              {"penalty_check_interval", task.penalty_check_interval},
              {"penalty_per_violation", task.penalty_per_violation},
              {"upright", upright},
              {"only_feet_touch_ground", task.only_feet_touch_ground},
              {"end_when_fallen", task.end_when_fallen},
              {"fall_penalty_per_violation", task.fall_penalty_per_violation}};
}

Json toJson(const GaSettings& ga) {
  Json overrides = Json::object();
  for (const auto& [joint, ranges] : ga.joint_gene_ranges) overrides[joint] = toJson(ranges);
  Json json{{"genotype_dimension", ga.genotype_dimension},
              {"number_of_individuals", ga.number_of_individuals},
              {"number_of_generations", ga.number_of_generations},
              {"selection_rate", ga.selection_rate},
              {"discard_rate", ga.discard_rate},
              {"mutation_probability", ga.mutation_probability},
              {"min_mutation_probability", ga.min_mutation_probability},
              {"max_mutation_probability", ga.max_mutation_probability},
              {"mutation_probability_normalizer", ga.mutation_probability_normalizer},
              {"mutation_mode", text(toString(ga.mutation_mode))},
              {"good_solution_value", ga.good_solution_value},
              {"load_generation", ga.load_generation},
              {"generation_file", ga.generation_file},
              {"seed", ga.seed},
              {"threads", ga.threads},
              {"first_generation_factor", ga.first_generation_factor},
              {"selection", text(toString(ga.selection))},
              {"crossover", text(toString(ga.crossover))},
              {"mutation_range", ga.mutation_range},
              {"elite_similarity_threshold", ga.elite_similarity_threshold},
              {"gene_ranges", toJson(ga.gene_ranges)},
              {"joint_gene_ranges", overrides}};
  if (ga.good_solution_error_percent) json["good_solution_error_percent"] = *ga.good_solution_error_percent;
  return json;
}

Json toJson(const EvolutionSettings& evolution) {
  Json json{{"show_rendering", evolution.show_rendering},
              {"structure_debug", evolution.structure_debug},
              {"load_environment", evolution.load_environment},
              {"load_environment_file", evolution.load_environment_file},
              {"save_environment_at_last_frame", evolution.save_environment_at_last_frame},
              {"save_environment_file", evolution.save_environment_file},
              {"camera", Json{{"position", toJson(evolution.camera.position)},
                              {"roll_deg", evolution.camera.roll_deg},
                              {"pitch_deg", evolution.camera.pitch_deg},
                              {"yaw_deg", evolution.camera.yaw_deg}}},
              {"structure_position", toJson(evolution.structure_position)},
              {"scene_model_name", evolution.scene_model_name},
              {"optimiser", text(toString(evolution.ga.optimiser))},
              {"cmaes", Json{{"population", evolution.ga.cmaes.population},
                             {"initial_step_size", evolution.ga.cmaes.initial_step_size},
                             {"restarts", evolution.ga.cmaes.restarts},
                             {"max_restarts", evolution.ga.cmaes.max_restarts}}},
              {"ga", toJson(evolution.ga)}};
  // Optional: only a document that keeps an animation has it.
  if (!evolution.animation_genome.empty()) json["animation_genome"] = evolution.animation_genome;
  return json;
}

Json toJson(const Scene& scene) {
  Json json{{"gravity", toJson(scene.gravity)},
            {"has_ground", scene.has_ground},
            {"ground_static_friction", scene.ground_static_friction},
            {"ground_dynamic_friction", scene.ground_dynamic_friction},
            {"ground_restitution", scene.ground_restitution},
            {"physics_step", scene.physics_step},
            {"control_interval", scene.control_interval},
            {"solver_iterations", scene.solver_iterations},
            {"playback_rate", scene.playback_rate},
            {"blow_up_speed", scene.blow_up_speed},
            {"uncontrolled_joints", text(toString(scene.uncontrolled_joints))}};
  if (!scene.robust_steps.empty()) json["robust_steps"] = scene.robust_steps;
  return json;
}

Json toJson(const EditorView& view) {
  return Json{{"orbit_target", toJson(view.orbit_target)},
              {"orbit_distance", view.orbit_distance},
              {"orbit_yaw_deg", view.orbit_yaw_deg},
              {"orbit_pitch_deg", view.orbit_pitch_deg}};
}

bool isScalar(const Json& json) { return !json.is_object() && !json.is_array(); }

/// One scalar as JSON text; bytes that are not UTF-8 become U+FFFD instead of throwing.
std::string dumpScalar(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

/// Pretty-prints with two-space indents, keeping arrays of scalars on one line.
void print(const Json& json, int indent, std::string& out) {
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  const std::string outer(static_cast<std::size_t>(indent), ' ');
  if (json.is_object()) {
    if (json.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& [key, value] : json.items()) {
      if (!first) out += ",\n";
      first = false;
      out += inner + dumpScalar(Json(key)) + ": ";
      print(value, indent + 2, out);
    }
    out += "\n" + outer + "}";
  } else if (json.is_array()) {
    if (std::all_of(json.begin(), json.end(), isScalar)) {
      out += "[";
      for (std::size_t i = 0; i < json.size(); ++i) out += (i ? ", " : "") + dumpScalar(json[i]);
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < json.size(); ++i) {
      out += (i ? ",\n" : "") + inner;
      print(json[i], indent + 2, out);
    }
    out += "\n" + outer + "]";
  } else {
    out += dumpScalar(json);
  }
}

}  // namespace

std::string projectToJson(const Project& project) {
  const Json json{{"format_version", kProjectFormatVersion},
                  {"name", project.name},
                  {"structure", Json{{"bodies", arrayOf(project.structure.bodies)},
                                     {"hinges", arrayOf(project.structure.hinges)},
                                     {"fixed_joints", arrayOf(project.structure.fixed_joints)}}},
                  {"task", toJson(project.task)},
                  {"evolution", toJson(project.evolution)},
                  {"scene", toJson(project.scene)},
                  {"view", toJson(project.view)}};
  std::string out;
  print(json, 0, out);
  return out + "\n";
}

Diagnostics saveProjectJson(const Project& project, const std::filesystem::path& path) {
  return writeFileAtomically(path, projectToJson(project));
}

}  // namespace gac::io
