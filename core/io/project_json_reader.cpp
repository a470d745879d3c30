// Reads the native project format (`NAME.gac.json`, docs/file-formats.md) into a Project.
// Every type problem names the JSON pointer and the real line; unknown keys are warnings.

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core/io/json_locations.hpp"
#include "core/io/parsed_project.hpp"
#include "core/io/project_files.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

using Json = nlohmann::ordered_json;

/// The file, its value lines and the diagnostics being collected.
class JsonContext {
 public:
  JsonContext(std::string file, const JsonLocations& locations, Diagnostics& diagnostics)
      : file_(std::move(file)), locations_(locations), diagnostics_(diagnostics) {}

  SourceRef at(const std::string& pointer) const {
    return SourceRef{file_, locations_.lineOf(pointer), pointer.empty() ? "/" : pointer};
  }
  void error(const std::string& pointer, std::string message) { diagnostics_.error(at(pointer), std::move(message)); }
  void warning(const std::string& pointer, std::string message) { diagnostics_.warning(at(pointer), std::move(message)); }

 private:
  std::string file_;
  const JsonLocations& locations_;
  Diagnostics& diagnostics_;
};

std::string describe(const Json& value) {
  if (value.is_string()) return "the string " + value.dump();
  if (value.is_number_float() && !std::isfinite(value.get<double>())) return "a non-finite number";
  return std::string(value.is_number() ? "the number " + value.dump() : std::string(value.type_name()));
}

/// Reads the keys of one JSON object into model fields; on destruction warns about every
/// key nobody asked for.
class ObjectReader {
 public:
  ObjectReader(JsonContext& context, const Json& object, std::string pointer)
      : context_(context), object_(object), pointer_(std::move(pointer)) {}
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;
  // A destructor must not throw (that would end the process): should warning fail (out of
  // memory), the warning is what is lost.
  ~ObjectReader() {
    try {
      for (const auto& [key, value] : object_.items())
        if (!used_.count(key)) context_.warning(path(key), "unknown key \"" + key + "\" (ignored)");
    } catch (...) {
    }
  }

  const std::string& pointer() const { return pointer_; }
  JsonContext& context() { return context_; }
  std::string path(const std::string& key) const { return pointer_ + "/" + jsonPointerToken(key); }

  const Json* find(const std::string& key) {
    used_.insert(key);
    auto found = object_.find(key);
    return found == object_.end() ? nullptr : &*found;
  }

  /// Like find, but a missing key is an error.
  const Json* require(const std::string& key) {
    const Json* value = find(key);
    if (!value) context_.error(pointer_, "missing required key \"" + key + "\"");
    return value;
  }

  void number(const std::string& key, double& out) {
    if (const Json* value = find(key)) readNumber(*value, path(key), out);
  }
  void integer(const std::string& key, int& out) {
    const Json* value = find(key);
    if (!value) return;
    long long wide = 0;
    if (readInteger(*value, path(key), wide, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()))
      out = static_cast<int>(wide);
  }
  void seed(const std::string& key, std::uint64_t& out) {
    const Json* value = find(key);
    if (!value) return;
    if (value->is_number_unsigned()) out = value->get<std::uint64_t>();
    else context_.error(path(key), "expected a non-negative integer, got " + describe(*value));
  }
  void boolean(const std::string& key, bool& out) {
    const Json* value = find(key);
    if (!value) return;
    if (value->is_boolean()) out = value->get<bool>();
    else context_.error(path(key), "expected true or false, got " + describe(*value));
  }
  void text(const std::string& key, std::string& out) {
    if (const Json* value = find(key)) readText(*value, path(key), out);
  }
  void requiredText(const std::string& key, std::string& out) {
    if (const Json* value = require(key)) readText(*value, path(key), out);
  }
  void numberList(const std::string& key, std::vector<double>& out) {
    const Json* value = find(key);
    if (!value) return;
    if (!value->is_array()) {
      context_.error(path(key), "expected a list of numbers, got " + describe(*value));
      return;
    }
    std::vector<double> numbers(value->size());
    bool ok = true;
    for (std::size_t i = 0; i < numbers.size(); ++i)
      ok = readNumber((*value)[i], path(key) + "/" + std::to_string(i), numbers[i]) && ok;
    if (ok) out = std::move(numbers);
  }
  void vec3(const std::string& key, Vec3& out) { triple(key, out, {&Vec3::x, &Vec3::y, &Vec3::z}, "numbers"); }
  void flags(const std::string& key, AxisFlags& out) {
    triple(key, out, {&AxisFlags::x, &AxisFlags::y, &AxisFlags::z}, "booleans (x, y, z)");
  }
  void colour(const std::string& key, Colour& out) {
    triple(key, out, {&Colour::r, &Colour::g, &Colour::b}, "numbers (r, g, b)");
  }
  template <typename Enum>
  void enumeration(const std::string& key, Enum& out, std::optional<Enum> (*parse)(std::string_view),
                   std::string_view names, const std::string& what) {
    const Json* value = find(key);
    if (!value) return;
    std::string name;
    if (!readText(*value, path(key), name)) return;
    if (auto parsed = parse(name)) out = *parsed;
    else context_.error(path(key), unknownName(what, name, names));
  }

  /// The object at `key`, or nullptr (an error if present but not an object).
  const Json* object(const std::string& key) {
    const Json* value = find(key);
    if (value && !value->is_object()) {
      context_.error(path(key), "expected an object, got " + describe(*value));
      return nullptr;
    }
    return value;
  }
  /// The array at `key`, or nullptr (an error if present but not an array).
  const Json* array(const std::string& key) {
    const Json* value = find(key);
    if (value && !value->is_array()) {
      context_.error(path(key), "expected an array, got " + describe(*value));
      return nullptr;
    }
    return value;
  }

  bool readNumber(const Json& value, const std::string& at, double& out) {
    if (!value.is_number()) {
      context_.error(at, "expected a number, got " + describe(value));
      return false;
    }
    out = value.get<double>();
    return true;
  }
  bool readText(const Json& value, const std::string& at, std::string& out) {
    if (!value.is_string()) {
      context_.error(at, "expected a string, got " + describe(value));
      return false;
    }
    out = value.get<std::string>();
    return true;
  }
  bool readInteger(const Json& value, const std::string& at, long long& out, long long low, long long high) {
    double as_double = value.is_number() ? value.get<double>() : 0.0;
    if (!value.is_number() || (value.is_number_float() && as_double != std::floor(as_double))) {
      context_.error(at, "expected an integer, got " + describe(value));
      return false;
    }
    if (value.is_number_unsigned() ? value.get<std::uint64_t>() > static_cast<std::uint64_t>(high)
                                   : (as_double < static_cast<double>(low) || as_double > static_cast<double>(high))) {
      context_.error(at, "integer " + value.dump() + " is out of range");
      return false;
    }
    out = value.is_number_float() ? static_cast<long long>(as_double) : value.get<long long>();
    return true;
  }

 private:
  /// Reads the array of 3 `kind` at `key` into out's `parts` (numbers or booleans, as the
  /// parts are); out keeps its value unless all 3 are good.
  template <typename Triple, typename Part>
  void triple(const std::string& key, Triple& out, Part Triple::*const (&parts)[3], const std::string& kind) {
    const Json* value = find(key);
    if (!value) return;
    std::array<Part, 3> read{};
    bool good = value->is_array() && value->size() == 3;
    for (std::size_t i = 0; good && i < 3; ++i) {
      const Json& item = (*value)[i];
      if constexpr (std::is_same_v<Part, bool>) {
        good = item.is_boolean();
        if (good) read[i] = item.get<bool>();
      } else {
        good = item.is_number();
        if (good) read[i] = static_cast<Part>(item.get<double>());
      }
    }
    if (!good) {
      context_.error(path(key), "expected an array of 3 " + kind + ", got " + value->dump());
      return;
    }
    for (std::size_t i = 0; i < 3; ++i) out.*parts[i] = read[i];
  }

  JsonContext& context_;
  const Json& object_;
  std::string pointer_;
  std::set<std::string> used_;
};

/// Calls `read(item, pointer)` for each object in the array at `key`.
template <typename ReadItem>
void forEachObject(ObjectReader& parent, const std::string& key, ReadItem read) {
  const Json* items = parent.array(key);
  if (!items) return;
  for (std::size_t i = 0; i < items->size(); ++i) {
    const std::string pointer = parent.path(key) + "/" + std::to_string(i);
    if (!(*items)[i].is_object()) parent.context().error(pointer, "expected an object, got " + describe((*items)[i]));
    else read((*items)[i], pointer);
  }
}

// --- structure -----------------------------------------------------------------------------

Body readBody(JsonContext& context, const Json& json, const std::string& pointer) {
  Body body;
  body.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  fields.requiredText("name", body.name);
  fields.text("material", body.material);
  fields.colour("colour", body.colour);
  fields.enumeration("shape", body.shape, parseBodyShape, bodyShapeNames(), "body type");
  fields.vec3("position", body.position);
  if (const Json* orientation = fields.object("orientation")) {
    ObjectReader angle_axis(context, *orientation, fields.path("orientation"));
    angle_axis.number("angle_deg", body.orientation.angle_deg);
    angle_axis.vec3("axis", body.orientation.axis);
  }
  fields.vec3("com_offset", body.com_offset);
  fields.number("mass", body.mass);
  fields.vec3("half_extents", body.half_extents);
  fields.number("radius", body.radius);
  fields.boolean("is_static", body.is_static);
  return body;
}

HingeJoint readHinge(JsonContext& context, const Json& json, const std::string& pointer) {
  HingeJoint hinge;
  hinge.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  fields.requiredText("name", hinge.name);
  fields.requiredText("body0", hinge.body0);
  fields.requiredText("body1", hinge.body1);
  fields.vec3("anchor", hinge.anchor);
  fields.vec3("axis", hinge.axis);
  fields.number("limit_low_deg", hinge.limit_low_deg);
  fields.number("limit_high_deg", hinge.limit_high_deg);
  fields.number("max_force", hinge.max_force);
  return hinge;
}

FixedJoint readFixedJoint(JsonContext& context, const Json& json, const std::string& pointer) {
  FixedJoint joint;
  joint.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  fields.text("name", joint.name);
  fields.requiredText("body0", joint.body0);
  fields.requiredText("body1", joint.body1);
  return joint;
}

void readStructure(ObjectReader& fields, Structure& structure) {
  JsonContext& context = fields.context();
  forEachObject(fields, "bodies", [&](const Json& json, const std::string& pointer) {
    structure.bodies.push_back(readBody(context, json, pointer));
  });
  forEachObject(fields, "hinges", [&](const Json& json, const std::string& pointer) {
    structure.hinges.push_back(readHinge(context, json, pointer));
  });
  forEachObject(fields, "fixed_joints", [&](const Json& json, const std::string& pointer) {
    structure.fixed_joints.push_back(readFixedJoint(context, json, pointer));
  });
}

// --- task ---------------------------------------------------------------------------------

PositionGoal readPositionGoal(JsonContext& context, const Json& json, const std::string& pointer, bool needs_body) {
  PositionGoal goal;
  goal.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  if (needs_body) fields.requiredText("body", goal.body);
  fields.boolean("absolute", goal.absolute);
  fields.vec3("target", goal.target);
  fields.flags("use", goal.use);
  fields.vec3("max_distance", goal.max_distance);
  fields.flags("control_only_at_end", goal.control_only_at_end);
  fields.flags("accurate", goal.accurate);
  fields.vec3("tolerance", goal.tolerance);
  return goal;
}

VelocityGoal readVelocityGoal(JsonContext& context, const Json& json, const std::string& pointer, bool needs_body) {
  VelocityGoal goal;
  goal.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  if (needs_body) fields.requiredText("body", goal.body);
  fields.vec3("velocity", goal.velocity);
  fields.vec3("max_difference", goal.max_difference);
  return goal;
}

KeyPose readKeyPose(JsonContext& context, const Json& json, const std::string& pointer) {
  KeyPose pose;
  pose.source = context.at(pointer);
  ObjectReader fields(context, json, pointer);
  if (const Json* time = fields.require("time")) fields.readNumber(*time, fields.path("time"), pose.time);
  forEachObject(fields, "targets", [&](const Json& target_json, const std::string& target_pointer) {
    KeyPoseTarget target;
    ObjectReader target_fields(context, target_json, target_pointer);
    target_fields.text("body", target.body);
    target_fields.boolean("absolute", target.absolute);
    target_fields.vec3("position", target.position);
    target_fields.flags("use", target.use);
    target_fields.vec3("tolerance", target.tolerance);
    pose.targets.push_back(target);
  });
  return pose;
}

void readController(ObjectReader& fields, ControllerSettings& controller) {
  JsonContext& context = fields.context();
  fields.enumeration("kind", controller.kind, parseControllerKind, controllerKindNames(), "controller kind");
  fields.number("tracking_gain", controller.tracking_gain);
  fields.number("ramp_seconds", controller.ramp_seconds);
  forEachObject(fields, "mirrored", [&](const Json& json, const std::string& pointer) {
    MirroredJoints pair;
    ObjectReader pair_fields(context, json, pointer);
    pair_fields.requiredText("left", pair.left);
    pair_fields.requiredText("right", pair.right);
    controller.mirrored.push_back(pair);
  });
  if (const Json* balance = fields.object("balance")) {
    ObjectReader balance_fields(context, *balance, fields.path("balance"));
    balance_fields.text("body", controller.balance.body);
    if (const Json* signals = balance_fields.array("signals")) {
      controller.balance.signals.clear();
      for (std::size_t i = 0; i < signals->size(); ++i) {
        const std::string pointer = balance_fields.path("signals") + "/" + std::to_string(i);
        std::string name;
        if (!balance_fields.readText((*signals)[i], pointer, name)) continue;
        if (auto signal = parseBalanceSignal(name)) controller.balance.signals.push_back(*signal);
        else context.error(pointer, unknownName("balance signal", name, balanceSignalNames()));
      }
    }
    balance_fields.number("max_gain", controller.balance.max_gain);
    balance_fields.number("forward_speed", controller.balance.forward_speed);
    balance_fields.boolean("by_leg", controller.balance.by_leg);
  }
}

void readTask(ObjectReader& fields, Task& task) {
  JsonContext& context = fields.context();
  if (const Json* steps = fields.array("time_steps")) {
    task.time_steps.clear();
    for (std::size_t i = 0; i < steps->size(); ++i) {
      double step = 0.0;
      if (fields.readNumber((*steps)[i], fields.path("time_steps") + "/" + std::to_string(i), step))
        task.time_steps.push_back(step);
    }
  }
  fields.number("standard_distance", task.standard_distance);
  fields.number("standard_velocity", task.standard_velocity);
  fields.number("standard_energy", task.standard_energy);
  if (const Json* joints = fields.array("controlled_joints")) {
    for (std::size_t i = 0; i < joints->size(); ++i) {
      std::string name;
      if (fields.readText((*joints)[i], fields.path("controlled_joints") + "/" + std::to_string(i), name))
        task.controlled_joints.push_back(name);
    }
  }
  if (const Json* controller = fields.object("controller")) {
    ObjectReader controller_fields(context, *controller, fields.path("controller"));
    readController(controller_fields, task.controller);
  }
  if (const Json* feet = fields.array("foot_bodies")) {
    for (std::size_t i = 0; i < feet->size(); ++i) {
      std::string name;
      if (fields.readText((*feet)[i], fields.path("foot_bodies") + "/" + std::to_string(i), name))
        task.foot_bodies.push_back(name);
    }
  }
  fields.boolean("com_position_controlled", task.com_position_controlled);
  if (const Json* goal = fields.object("com_position_goal"))
    task.com_position_goal = readPositionGoal(context, *goal, fields.path("com_position_goal"), false);
  forEachObject(fields, "body_position_goals", [&](const Json& json, const std::string& pointer) {
    task.body_position_goals.push_back(readPositionGoal(context, json, pointer, true));
  });
  fields.boolean("com_velocity_controlled", task.com_velocity_controlled);
  if (const Json* goal = fields.object("com_velocity_goal"))
    task.com_velocity_goal = readVelocityGoal(context, *goal, fields.path("com_velocity_goal"), false);
  forEachObject(fields, "body_velocity_goals", [&](const Json& json, const std::string& pointer) {
    task.body_velocity_goals.push_back(readVelocityGoal(context, json, pointer, true));
  });
  fields.boolean("energy_minimised", task.energy_minimised);
  if (const Json* weights = fields.object("energy_weights")) {
    ObjectReader weight_fields(context, *weights, fields.path("energy_weights"));
    for (const auto& [body, weight] : weights->items()) {
      double value = 1.0;
      weight_fields.find(body);
      if (weight_fields.readNumber(weight, weight_fields.path(body), value)) task.energy_weights[body] = value;
    }
  }
  forEachObject(fields, "key_poses", [&](const Json& json, const std::string& pointer) {
    task.key_poses.push_back(readKeyPose(context, json, pointer));
  });
  fields.enumeration("penalty_mode", task.penalty_mode, parsePenaltyMode, penaltyModeNames(), "penalty mode");
  fields.number("penalty_check_interval", task.penalty_check_interval);
  fields.number("penalty_per_violation", task.penalty_per_violation);
  forEachObject(fields, "upright", [&](const Json& json, const std::string& pointer) {
    UprightRequirement requirement;
    requirement.source = context.at(pointer);
    ObjectReader requirement_fields(context, json, pointer);
    if (const Json* body = requirement_fields.require("body"))
      requirement_fields.readText(*body, requirement_fields.path("body"), requirement.body);
    requirement_fields.number("max_tilt_deg", requirement.max_tilt_deg);
    requirement_fields.number("min_height", requirement.min_height);
    task.upright.push_back(requirement);
  });
  fields.boolean("only_feet_touch_ground", task.only_feet_touch_ground);
  fields.boolean("end_when_fallen", task.end_when_fallen);
  fields.number("fall_penalty_per_violation", task.fall_penalty_per_violation);
}

// --- evolution settings ---------------------------------------------------------------------

void readGeneRange(ObjectReader& parent, const std::string& key, GeneRange& range) {
  if (const Json* json = parent.object(key)) {
    ObjectReader fields(parent.context(), *json, parent.path(key));
    fields.number("min", range.min);
    fields.number("max", range.max);
  }
}

void readSinusoidRanges(JsonContext& context, const Json& json, const std::string& pointer, SinusoidRanges& ranges) {
  ObjectReader fields(context, json, pointer);
  readGeneRange(fields, "amplitude_deg", ranges.amplitude_deg);
  readGeneRange(fields, "frequency_rad_per_s", ranges.frequency_rad_per_s);
  readGeneRange(fields, "phase_deg", ranges.phase_deg);
}

void readGa(ObjectReader& fields, GaSettings& ga) {
  fields.integer("genotype_dimension", ga.genotype_dimension);
  fields.integer("number_of_individuals", ga.number_of_individuals);
  fields.integer("number_of_generations", ga.number_of_generations);
  fields.number("selection_rate", ga.selection_rate);
  fields.number("discard_rate", ga.discard_rate);
  fields.number("mutation_probability", ga.mutation_probability);
  fields.number("min_mutation_probability", ga.min_mutation_probability);
  fields.number("max_mutation_probability", ga.max_mutation_probability);
  fields.number("mutation_probability_normalizer", ga.mutation_probability_normalizer);
  fields.enumeration("mutation_mode", ga.mutation_mode, parseMutationMode, mutationModeNames(), "mutation mode");
  fields.number("good_solution_value", ga.good_solution_value);
  if (fields.find("good_solution_error_percent")) {
    double percent = 0.0;
    fields.number("good_solution_error_percent", percent);
    ga.good_solution_error_percent = percent;
  }
  fields.boolean("load_generation", ga.load_generation);
  fields.text("generation_file", ga.generation_file);
  fields.seed("seed", ga.seed);
  fields.integer("threads", ga.threads);
  fields.number("first_generation_factor", ga.first_generation_factor);
  fields.enumeration("selection", ga.selection, parseSelectionMethod, selectionMethodNames(), "selection method");
  fields.enumeration("crossover", ga.crossover, parseCrossoverMethod, crossoverMethodNames(), "crossover method");
  fields.number("mutation_range", ga.mutation_range);
  fields.number("elite_similarity_threshold", ga.elite_similarity_threshold);
  if (const Json* ranges = fields.object("gene_ranges"))
    readSinusoidRanges(fields.context(), *ranges, fields.path("gene_ranges"), ga.gene_ranges);
  if (const Json* overrides = fields.object("joint_gene_ranges")) {
    ObjectReader joint_fields(fields.context(), *overrides, fields.path("joint_gene_ranges"));
    for (const auto& [joint, ranges] : overrides->items()) {
      joint_fields.find(joint);
      if (!ranges.is_object()) {
        fields.context().error(joint_fields.path(joint), "expected an object, got " + describe(ranges));
        continue;
      }
      SinusoidRanges joint_ranges = ga.gene_ranges;
      readSinusoidRanges(fields.context(), ranges, joint_fields.path(joint), joint_ranges);
      ga.joint_gene_ranges[joint] = joint_ranges;
    }
  }
}

void readEvolution(ObjectReader& fields, EvolutionSettings& evolution) {
  fields.boolean("show_rendering", evolution.show_rendering);
  fields.boolean("structure_debug", evolution.structure_debug);
  fields.boolean("load_environment", evolution.load_environment);
  fields.text("load_environment_file", evolution.load_environment_file);
  fields.boolean("save_environment_at_last_frame", evolution.save_environment_at_last_frame);
  fields.text("save_environment_file", evolution.save_environment_file);
  if (const Json* camera = fields.object("camera")) {
    ObjectReader camera_fields(fields.context(), *camera, fields.path("camera"));
    camera_fields.vec3("position", evolution.camera.position);
    camera_fields.number("roll_deg", evolution.camera.roll_deg);
    camera_fields.number("pitch_deg", evolution.camera.pitch_deg);
    camera_fields.number("yaw_deg", evolution.camera.yaw_deg);
  }
  fields.vec3("structure_position", evolution.structure_position);
  fields.text("scene_model_name", evolution.scene_model_name);
  fields.numberList("animation_genome", evolution.animation_genome);
  // The optimiser's choice and CMA-ES's settings sit beside "ga" (model: GaSettings).
  fields.enumeration("optimiser", evolution.ga.optimiser, parseOptimiserKind, optimiserKindNames(), "optimiser");
  if (const Json* cmaes = fields.object("cmaes")) {
    ObjectReader cmaes_fields(fields.context(), *cmaes, fields.path("cmaes"));
    cmaes_fields.integer("population", evolution.ga.cmaes.population);
    cmaes_fields.number("initial_step_size", evolution.ga.cmaes.initial_step_size);
    cmaes_fields.boolean("restarts", evolution.ga.cmaes.restarts);
    cmaes_fields.integer("max_restarts", evolution.ga.cmaes.max_restarts);
  }
  if (const Json* ga = fields.object("ga")) {
    ObjectReader ga_fields(fields.context(), *ga, fields.path("ga"));
    readGa(ga_fields, evolution.ga);
  }
}

// --- scene and view ---------------------------------------------------------------------------

void readScene(ObjectReader& fields, Scene& scene) {
  fields.vec3("gravity", scene.gravity);
  fields.boolean("has_ground", scene.has_ground);
  fields.number("ground_static_friction", scene.ground_static_friction);
  fields.number("ground_dynamic_friction", scene.ground_dynamic_friction);
  fields.number("ground_restitution", scene.ground_restitution);
  fields.number("physics_step", scene.physics_step);
  fields.number("control_interval", scene.control_interval);
  fields.integer("solver_iterations", scene.solver_iterations);
  fields.numberList("robust_steps", scene.robust_steps);
  fields.number("playback_rate", scene.playback_rate);
  fields.number("blow_up_speed", scene.blow_up_speed);
  fields.enumeration("uncontrolled_joints", scene.uncontrolled_joints, parseUncontrolledJointMode,
                     uncontrolledJointModeNames(), "uncontrolled joint mode");
}

void readView(ObjectReader& fields, EditorView& view) {
  fields.vec3("orbit_target", view.orbit_target);
  fields.number("orbit_distance", view.orbit_distance);
  fields.number("orbit_yaw_deg", view.orbit_yaw_deg);
  fields.number("orbit_pitch_deg", view.orbit_pitch_deg);
}

template <typename Section, typename ReadSection>
void readSection(ObjectReader& root, const std::string& key, Section& section, ReadSection read) {
  if (const Json* json = root.object(key)) {
    ObjectReader fields(root.context(), *json, root.path(key));
    read(fields, section);
  }
}

/// The part of nlohmann's parse message after "line L, column C: ", plus the column.
std::string describeParseError(const std::string& what) {
  const std::string marker = "column ";
  auto column_at = what.find(marker);
  auto colon = column_at == std::string::npos ? std::string::npos : what.find(": ", column_at);
  if (colon == std::string::npos) return what;
  const std::string column = what.substr(column_at + marker.size(), colon - column_at - marker.size());
  return what.substr(colon + 2) + " (column " + column + ")";
}

void readProjectObject(JsonContext& context, const Json& root, Project& project) {
  ObjectReader fields(context, root, "");
  fields.find("format_version");  // checked by the caller
  fields.text("name", project.name);
  readSection(fields, "structure", project.structure, readStructure);
  readSection(fields, "task", project.task, readTask);
  readSection(fields, "evolution", project.evolution, readEvolution);
  readSection(fields, "scene", project.scene, readScene);
  readSection(fields, "view", project.view, readView);
}

/// nlohmann's message without its "[json.exception.NAME.NNN] " prefix.
std::string describeJsonException(const std::string& what) {
  const auto close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

}  // namespace

ParsedProject readProjectJson(std::string_view text, const std::string& file_name) {
  ParsedProject parsed;
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    parsed.diagnostics.error({file_name, 1, ""}, "the file is empty; expected a JSON project object");
    return parsed;
  }
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    parsed.diagnostics.error({file_name, lineOfOffset(text, e.byte == 0 ? 0 : e.byte - 1), ""},
                             "malformed JSON: " + describeParseError(e.what()));
    return parsed;
  } catch (const Json::exception& e) {
    // out_of_range: a number too large for a double; nlohmann gives no position.
    parsed.diagnostics.error({file_name, lineOfFirstOverflowingNumber(text), ""},
                             "malformed JSON: " + describeJsonException(e.what()));
    return parsed;
  }
  const JsonLocations locations = locateJsonValues(text);
  if (locations.too_deep) {
    parsed.diagnostics.error({file_name, 1, ""}, "objects and arrays nest too deeply for a GAC project");
    return parsed;
  }
  for (const auto& [pointer, line] : locations.lines)
    parsed.sources[pointer] = SourceRef{file_name, line, pointer.empty() ? "/" : pointer};
  JsonContext context(file_name, locations, parsed.diagnostics);
  for (const auto& pointer : locations.duplicate_keys)
    context.warning(pointer, "key appears twice in one object; the last one counts");
  if (!root.is_object()) {
    context.error("", "expected a JSON object holding a GAC project, got " + describe(root));
    return parsed;
  }

  const auto version = root.find("format_version");
  if (version == root.end()) {
    context.error("", "missing required key \"format_version\" (this GAC reads format_version " +
                          std::to_string(kProjectFormatVersion) + ")");
    return parsed;
  }
  if (!version->is_number_integer() || version->get<long long>() != kProjectFormatVersion) {
    context.error("/format_version", "unknown format_version " + version->dump() + " (this GAC reads format_version " +
                                         std::to_string(kProjectFormatVersion) + ")");
    return parsed;
  }
  readProjectObject(context, root, parsed.project);
  parsed.diagnostics = sortedByLine(parsed.diagnostics);
  return parsed;
}

Result<Project> parseProjectJson(std::string_view text, const std::string& file_name) {
  return finishLoading(readProjectJson(text, file_name));
}

}  // namespace gac::io
