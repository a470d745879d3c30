// Phenotype.xml (thesis appendix A.2): time steps, standardizing values, controlled joints,
// position and velocity goals, energy. Extensions: goal details inside the COM sections,
// <Tolerance x y z/> in a position goal, <Energy_weights>, <Foot_bodies>, <Key_poses>, <Penalties>, <Fall_check> (upright bodies,
// only feet touch the ground, end when fallen), <Controller> (the gait controller).

#include <sstream>

#include "core/io/json_locations.hpp"
#include "core/io/thesis_xml.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

using tinyxml2::XMLElement;

/// A counted list of <ITEM name="..."/> into `names`, each recorded at PATH/index.
void readNames(ElementReader& section, const char* item, const std::string& path, std::vector<std::string>& names) {
  readCounted(section, "number", item, [&](ElementReader& element, std::size_t i) {
    std::string name;
    element.text("name", name);
    names.push_back(name);
    element.file().record(indexed(path, i), element.at());
  });
}

/// The goal elements shared by Bodies_controlled_in_position/Body and COM_controlled_in_position.
void readPositionGoalParts(ElementReader& element, const std::string& path, PositionGoal& goal, Need goal_need) {
  readChild(element, "Goal", goal_need, path + "/target", [&](ElementReader& r) {
    r.boolean("is_the_desired_position", goal.absolute);
    r.vec3(goal.target);
    r.flags("use_", "", goal.use);
    element.file().record(path + "/use", r.at());
  });
  readChild(element, "Max_distance_accepted", Need::Optional, path + "/max_distance",
            [&](ElementReader& r) { r.vec3(goal.max_distance); });
  readChild(element, "Advanced_thresholds_control", Need::Optional, path + "/control_only_at_end", [&](ElementReader& r) {
    r.flags("control_", "_only_at_end", goal.control_only_at_end);
    r.flags("accurate_", "_control", goal.accurate);
    element.file().record(path + "/accurate", r.at());
  });
  readChild(element, "Tolerance", Need::Optional, path + "/tolerance", [&](ElementReader& r) { r.vec3(goal.tolerance); });
}

void readVelocityGoalParts(ElementReader& element, const std::string& path, VelocityGoal& goal, Need need) {
  readChild(element, "Desired_velocity", need, path + "/velocity", [&](ElementReader& r) { r.vec3(goal.velocity); });
  readChild(element, "Max_velocity_difference_accepted", Need::Optional, path + "/max_difference",
            [&](ElementReader& r) { r.vec3(goal.max_difference); });
}

/// Reads <Name value/> of a goal's Body.
void readGoalBodyName(ElementReader& element, const std::string& path, std::string& body) {
  readChild(element, "Name", Need::Required, path + "/body", [&](ElementReader& r) { r.text("value", body); });
}

/// The COM's and the bodies' goals of one kind ("position" or "velocity"):
/// <COM_controlled_in_KIND is_Controlled> with the COM goal's parts, and
/// <Bodies_controlled_in_KIND number> holding a <Body> goal each (its name and parts).
template <typename Goal>
void readGoals(ElementReader& root, const std::string& kind, bool& com_controlled, Goal& com_goal,
               std::vector<Goal>& body_goals, void (*read_parts)(ElementReader&, const std::string&, Goal&, Need)) {
  const std::string com_path = "/task/com_" + kind + "_goal";
  const std::string bodies_path = "/task/body_" + kind + "_goals";
  readChild(root, ("COM_controlled_in_" + kind).c_str(), Need::Optional, com_path, [&](ElementReader& r) {
    r.boolean("is_Controlled", com_controlled);
    com_goal.source = r.at();
    read_parts(r, com_path, com_goal, Need::Optional);
  });
  readChild(root, ("Bodies_controlled_in_" + kind).c_str(), Need::Optional, bodies_path, [&](ElementReader& r) {
    readCounted(r, "number", "Body", [&](ElementReader& body, std::size_t i) {
      const std::string path = indexed(bodies_path, i);
      Goal goal;
      goal.source = body.at();
      body.file().record(path, goal.source);
      readGoalBodyName(body, path, goal.body);
      read_parts(body, path, goal, Need::Required);
      body_goals.push_back(goal);
    });
  });
}

void readValuationParameters(ElementReader& element, Task& task) {
  readChild(element, "Time_steps", Need::Required, "/task/time_steps",
            [&](ElementReader& steps) { task.time_steps = readStepList(steps, "/task/time_steps"); });
  if (const XMLElement* values = element.child("Standardizing_values")) {
    ElementReader r(element.file(), *values);
    r.number("distance", task.standard_distance);
    r.number("velocity", task.standard_velocity);
    r.number("energy", task.standard_energy);
    element.file().record("/task/standard_distance", r.at("distance"));
    element.file().record("/task/standard_velocity", r.at("velocity"));
    element.file().record("/task/standard_energy", r.at("energy"));
  }
  readChild(element, "Joints_controlled", Need::Optional, "/task/controlled_joints", [&](ElementReader& joints) {
    readNames(joints, "Joint", "/task/controlled_joints", task.controlled_joints);
  });
}

void readKeyPoses(ElementReader& section, Task& task) {
  readCounted(section, "number", "Key_pose", [&](ElementReader& element, std::size_t i) {
    const std::string path = indexed("/task/key_poses", i);
    KeyPose pose;
    pose.source = element.at();
    element.file().record(path, pose.source);
    element.number("time", pose.time);
    const auto targets = element.children("Target");
    for (std::size_t t = 0; t < targets.size(); ++t) {
      ElementReader r(element.file(), *targets[t]);
      KeyPoseTarget target;
      r.text("body", target.body, Need::Optional);
      r.boolean("is_the_desired_position", target.absolute, Need::Optional);
      r.vec3(target.position);
      r.flags("use_", "", target.use, Need::Optional);
      r.vec3(target.tolerance, Need::Optional, "tolerance_");
      element.file().record(indexed(path + "/targets", t), r.at());
      pose.targets.push_back(target);
    }
    task.key_poses.push_back(pose);
  });
}

void readController(ElementReader& r, ControllerSettings& controller) {
  readEnum(r, "kind", controller.kind, parseControllerKind, controllerKindNames(), "controller kind");
  r.number("tracking_gain", controller.tracking_gain, Need::Optional);
  r.number("ramp_seconds", controller.ramp_seconds, Need::Optional);
  const auto pairs = r.children("Mirrored");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ElementReader pair(r.file(), *pairs[i]);
    MirroredJoints joints;
    pair.text("left", joints.left);
    pair.text("right", joints.right);
    r.file().record(indexed("/task/controller/mirrored", i), pair.at());
    controller.mirrored.push_back(joints);
  }
  const auto balances = r.children("Balance");
  if (balances.empty()) return;
  ElementReader balance(r.file(), *balances.front());
  r.file().record("/task/controller/balance", balance.at());
  if (balances.size() > 1) r.file().error(ElementReader(r.file(), *balances[1]).at(), "a second <Balance> in <Controller>");
  balance.text("body", controller.balance.body, Need::Optional);
  std::string signals;
  if (balance.text("signals", signals, Need::Optional)) {
    controller.balance.signals.clear();
    std::istringstream words(signals);
    for (std::string word; words >> word;) {
      if (auto signal = parseBalanceSignal(word)) controller.balance.signals.push_back(*signal);
      else r.file().error(balance.at("signals"), unknownName("balance signal", word, balanceSignalNames()));
    }
  }
  balance.number("max_gain", controller.balance.max_gain, Need::Optional);
  balance.number("forward_speed", controller.balance.forward_speed, Need::Optional);
  balance.boolean("by_leg", controller.balance.by_leg, Need::Optional);
}

void writeController(XMLElement& root, const ControllerSettings& controller) {
  if (controller == ControllerSettings{}) return;
  XMLElement* element = addElement(root, "Controller");
  element->SetAttribute("kind", std::string(toString(controller.kind)).c_str());
  element->SetAttribute("tracking_gain", xmlNumber(controller.tracking_gain).c_str());
  element->SetAttribute("ramp_seconds", xmlNumber(controller.ramp_seconds).c_str());
  for (const MirroredJoints& pair : controller.mirrored) {
    XMLElement* mirrored = addElement(*element, "Mirrored");
    mirrored->SetAttribute("left", pair.left.c_str());
    mirrored->SetAttribute("right", pair.right.c_str());
  }
  XMLElement* balance = addElement(*element, "Balance");
  balance->SetAttribute("body", controller.balance.body.c_str());
  std::string signals;
  for (BalanceSignal signal : controller.balance.signals) {
    if (!signals.empty()) signals += ' ';
    signals += toString(signal);
  }
  balance->SetAttribute("signals", signals.c_str());
  balance->SetAttribute("max_gain", xmlNumber(controller.balance.max_gain).c_str());
  balance->SetAttribute("forward_speed", xmlNumber(controller.balance.forward_speed).c_str());
  if (controller.balance.by_leg) balance->SetAttribute("by_leg", xmlBool(true));
}

// --- writing --------------------------------------------------------------------------------

void writePositionGoalParts(XMLElement& element, const PositionGoal& goal) {
  XMLElement* target = addElement(element, "Goal");
  target->SetAttribute("is_the_desired_position", xmlBool(goal.absolute));
  setVec3(*target, goal.target);
  setFlags(*target, "use_", "", goal.use);
  setVec3(*addElement(element, "Max_distance_accepted"), goal.max_distance);
  XMLElement* thresholds = addElement(element, "Advanced_thresholds_control");
  setFlags(*thresholds, "control_", "_only_at_end", goal.control_only_at_end);
  setFlags(*thresholds, "accurate_", "_control", goal.accurate);
  if (!(goal.tolerance == Vec3{})) setVec3(*addElement(element, "Tolerance"), goal.tolerance);
}

void writeVelocityGoalParts(XMLElement& element, const VelocityGoal& goal) {
  setVec3(*addElement(element, "Desired_velocity"), goal.velocity);
  setVec3(*addElement(element, "Max_velocity_difference_accepted"), goal.max_difference);
}

/// The COM's and the bodies' goals of one kind, as readGoals reads them (the COM goal's parts
/// only when it is not the default).
template <typename Goal>
void writeGoals(XMLElement& root, const std::string& kind, bool com_controlled, const Goal& com_goal,
                const std::vector<Goal>& body_goals, void (*write_parts)(XMLElement&, const Goal&)) {
  XMLElement* com = addElement(root, ("COM_controlled_in_" + kind).c_str());
  com->SetAttribute("is_Controlled", xmlBool(com_controlled));
  if (!(com_goal == Goal{})) write_parts(*com, com_goal);
  XMLElement* bodies = addElement(root, ("Bodies_controlled_in_" + kind).c_str());
  bodies->SetAttribute("number", static_cast<std::uint64_t>(body_goals.size()));
  for (const Goal& goal : body_goals) {
    XMLElement* body = addElement(*bodies, "Body");
    addNamed(*body, "Name", "value", goal.body);
    write_parts(*body, goal);
  }
}

}  // namespace

void readPhenotypeXml(ElementReader& root, Task& task) {
  root.file().record("/task", root.at());
  readChild(root, "Valuation_parameters", Need::Required, "/task",
            [&](ElementReader& r) { readValuationParameters(r, task); });

  readGoals(root, "position", task.com_position_controlled, task.com_position_goal, task.body_position_goals,
            readPositionGoalParts);
  readGoals(root, "velocity", task.com_velocity_controlled, task.com_velocity_goal, task.body_velocity_goals,
            readVelocityGoalParts);
  readChild(root, "Energy_minimized", Need::Optional, "/task/energy_minimised",
            [&](ElementReader& r) { r.boolean("is_Controlled", task.energy_minimised); });

  readChild(root, "Energy_weights", Need::Optional, "/task/energy_weights", [&](ElementReader& r) {
    readCounted(r, "number", "Body", [&](ElementReader& body, std::size_t) {
      std::string name;
      double weight = 1.0;
      body.text("name", name);
      body.number("weight", weight);
      if (task.energy_weights.count(name)) body.file().error(body.at("name"), "a second energy weight for body \"" + name + "\"");
      task.energy_weights[name] = weight;
      body.file().record("/task/energy_weights/" + jsonPointerToken(name), body.at());
    });
  });
  readChild(root, "Foot_bodies", Need::Optional, "/task/foot_bodies",
            [&](ElementReader& r) { readNames(r, "Body", "/task/foot_bodies", task.foot_bodies); });
  readChild(root, "Key_poses", Need::Optional, "/task/key_poses", [&](ElementReader& r) { readKeyPoses(r, task); });
  readChild(root, "Penalties", Need::Optional, "/task/penalty_mode", [&](ElementReader& r) {
    readEnum(r, "mode", task.penalty_mode, parsePenaltyMode, penaltyModeNames(), "penalty mode");
    r.number("check_interval", task.penalty_check_interval, Need::Optional);
    r.number("per_violation", task.penalty_per_violation, Need::Optional);
    r.file().record("/task/penalty_check_interval", r.at("check_interval"));
    r.file().record("/task/penalty_per_violation", r.at("per_violation"));
  });
  readChild(root, "Controller", Need::Optional, "/task/controller", [&](ElementReader& r) { readController(r, task.controller); });
  readChild(root, "Fall_check", Need::Optional, "/task/upright", [&](ElementReader& r) {
    r.boolean("only_feet_touch_ground", task.only_feet_touch_ground, Need::Optional);
    r.boolean("end_when_fallen", task.end_when_fallen, Need::Optional);
    r.file().record("/task/only_feet_touch_ground", r.at("only_feet_touch_ground"));
    r.file().record("/task/end_when_fallen", r.at("end_when_fallen"));
    r.number("penalty_per_violation", task.fall_penalty_per_violation, Need::Optional);
    r.file().record("/task/fall_penalty_per_violation", r.at("penalty_per_violation"));
    const auto bodies = r.children("Upright");
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      ElementReader body(r.file(), *bodies[i]);
      UprightRequirement requirement;
      requirement.source = body.at();
      body.text("body", requirement.body);
      body.number("max_tilt_deg", requirement.max_tilt_deg, Need::Optional);
      body.number("min_height", requirement.min_height, Need::Optional);
      r.file().record(indexed("/task/upright", i), requirement.source);
      task.upright.push_back(requirement);
    }
  });
}

void writePhenotypeXml(const Task& task, tinyxml2::XMLDocument& document) {
  XMLElement* root = addElement(document, "Phenotype");
  XMLElement* valuation = addElement(*root, "Valuation_parameters");
  writeStepList(*valuation, "Time_steps", task.time_steps);
  XMLElement* standard = addElement(*valuation, "Standardizing_values");
  standard->SetAttribute("distance", xmlNumber(task.standard_distance).c_str());
  standard->SetAttribute("velocity", xmlNumber(task.standard_velocity).c_str());
  standard->SetAttribute("energy", xmlNumber(task.standard_energy).c_str());
  XMLElement* joints = addElement(*valuation, "Joints_controlled");
  joints->SetAttribute("number", static_cast<std::uint64_t>(task.controlled_joints.size()));
  for (const std::string& joint : task.controlled_joints) addNamed(*joints, "Joint", "name", joint);

  writeGoals(*root, "position", task.com_position_controlled, task.com_position_goal, task.body_position_goals,
             writePositionGoalParts);
  writeGoals(*root, "velocity", task.com_velocity_controlled, task.com_velocity_goal, task.body_velocity_goals,
             writeVelocityGoalParts);
  addElement(*root, "Energy_minimized")->SetAttribute("is_Controlled", xmlBool(task.energy_minimised));

  if (!task.energy_weights.empty()) {
    XMLElement* weights = addElement(*root, "Energy_weights");
    weights->SetAttribute("number", static_cast<std::uint64_t>(task.energy_weights.size()));
    for (const auto& [name, weight] : task.energy_weights) {
      XMLElement* body = addElement(*weights, "Body");
      body->SetAttribute("name", name.c_str());
      body->SetAttribute("weight", xmlNumber(weight).c_str());
    }
  }
  if (!task.foot_bodies.empty()) {
    XMLElement* feet = addElement(*root, "Foot_bodies");
    feet->SetAttribute("number", static_cast<std::uint64_t>(task.foot_bodies.size()));
    for (const std::string& name : task.foot_bodies) addElement(*feet, "Body")->SetAttribute("name", name.c_str());
  }
  if (!task.key_poses.empty()) {
    XMLElement* poses = addElement(*root, "Key_poses");
    poses->SetAttribute("number", static_cast<std::uint64_t>(task.key_poses.size()));
    for (const KeyPose& pose : task.key_poses) {
      XMLElement* element = addElement(*poses, "Key_pose");
      element->SetAttribute("time", xmlNumber(pose.time).c_str());
      for (const KeyPoseTarget& target : pose.targets) {
        XMLElement* t = addElement(*element, "Target");
        t->SetAttribute("body", target.body.c_str());
        t->SetAttribute("is_the_desired_position", xmlBool(target.absolute));
        setVec3(*t, target.position);
        setFlags(*t, "use_", "", target.use);
        setVec3(*t, target.tolerance, "tolerance_");
      }
    }
  }
  const Task defaults;
  if (task.penalty_mode != defaults.penalty_mode || task.penalty_check_interval != defaults.penalty_check_interval ||
      task.penalty_per_violation != defaults.penalty_per_violation) {
    XMLElement* penalties = addElement(*root, "Penalties");
    penalties->SetAttribute("mode", std::string(toString(task.penalty_mode)).c_str());
    penalties->SetAttribute("check_interval", xmlNumber(task.penalty_check_interval).c_str());
    penalties->SetAttribute("per_violation", xmlNumber(task.penalty_per_violation).c_str());
  }
  writeController(*root, task.controller);
  if (task.checksFalls() || task.end_when_fallen) {
    XMLElement* check = addElement(*root, "Fall_check");
    check->SetAttribute("only_feet_touch_ground", xmlBool(task.only_feet_touch_ground));
    check->SetAttribute("end_when_fallen", xmlBool(task.end_when_fallen));
    if (task.fall_penalty_per_violation != defaults.fall_penalty_per_violation)
      check->SetAttribute("penalty_per_violation", xmlNumber(task.fall_penalty_per_violation).c_str());
    for (const UprightRequirement& requirement : task.upright) {
      XMLElement* upright = addElement(*check, "Upright");
      upright->SetAttribute("body", requirement.body.c_str());
      upright->SetAttribute("max_tilt_deg", xmlNumber(requirement.max_tilt_deg).c_str());
      upright->SetAttribute("min_height", xmlNumber(requirement.min_height).c_str());
    }
  }
}

}  // namespace gac::io
