// Phenotype.xml (thesis appendix A.2): time steps, standardizing values, controlled joints,
// position and velocity goals, energy. Extensions: goal details inside the COM sections,
// <Tolerance x y z/> in a position goal, <Energy_weights>, <Foot_bodies>, <Key_poses>, <Penalties>.

#include "core/io/json_locations.hpp"
#include "core/io/thesis_xml.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

using tinyxml2::XMLElement;

std::string indexed(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

/// Reads child `name` with `read`, noting its place under `path`.
template <typename Read>
bool readChild(ElementReader& parent, const char* name, Need need, const std::string& path, Read read) {
  const XMLElement* child = parent.child(name, need);
  if (!child) return false;
  ElementReader reader(parent.file(), *child);
  parent.file().record(path, reader.at());
  read(reader);
  return true;
}

/// Reads a counted list <SECTION COUNT="n"><ITEM/>...</SECTION>, calling read(item, index).
template <typename ReadItem>
void readCounted(ElementReader& section, const char* count, const char* item, ReadItem read_item) {
  const auto items = section.children(item);
  section.checkCount(count, items.size(), item);
  for (std::size_t i = 0; i < items.size(); ++i) {
    ElementReader reader(section.file(), *items[i]);
    read_item(reader, i);
  }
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

void readValuationParameters(ElementReader& element, Task& task) {
  readChild(element, "Time_steps", Need::Required, "/task/time_steps", [&](ElementReader& steps) {
    task.time_steps.clear();
    readCounted(steps, "number", "Step", [&](ElementReader& step, std::size_t i) {
      double duration = 0.0;
      step.number("value", duration);
      task.time_steps.push_back(duration);
      element.file().record(indexed("/task/time_steps", i), step.at("value"));
    });
  });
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
    readCounted(joints, "number", "Joint", [&](ElementReader& joint, std::size_t i) {
      std::string name;
      joint.text("name", name);
      task.controlled_joints.push_back(name);
      element.file().record(indexed("/task/controlled_joints", i), joint.at());
    });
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

// --- writing --------------------------------------------------------------------------------

void addNamed(XMLElement& parent, const char* name, const char* attribute, const std::string& value) {
  addElement(parent, name)->SetAttribute(attribute, value.c_str());
}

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

}  // namespace

void readPhenotypeXml(ElementReader& root, Task& task) {
  root.file().record("/task", root.at());
  readChild(root, "Valuation_parameters", Need::Required, "/task",
            [&](ElementReader& r) { readValuationParameters(r, task); });

  readChild(root, "COM_controlled_in_position", Need::Optional, "/task/com_position_goal", [&](ElementReader& r) {
    r.boolean("is_Controlled", task.com_position_controlled);
    task.com_position_goal.source = r.at();
    readPositionGoalParts(r, "/task/com_position_goal", task.com_position_goal, Need::Optional);
  });
  readChild(root, "Bodies_controlled_in_position", Need::Optional, "/task/body_position_goals", [&](ElementReader& r) {
    readCounted(r, "number", "Body", [&](ElementReader& body, std::size_t i) {
      const std::string path = indexed("/task/body_position_goals", i);
      PositionGoal goal;
      goal.source = body.at();
      body.file().record(path, goal.source);
      readGoalBodyName(body, path, goal.body);
      readPositionGoalParts(body, path, goal, Need::Required);
      task.body_position_goals.push_back(goal);
    });
  });
  readChild(root, "COM_controlled_in_velocity", Need::Optional, "/task/com_velocity_goal", [&](ElementReader& r) {
    r.boolean("is_Controlled", task.com_velocity_controlled);
    task.com_velocity_goal.source = r.at();
    readVelocityGoalParts(r, "/task/com_velocity_goal", task.com_velocity_goal, Need::Optional);
  });
  readChild(root, "Bodies_controlled_in_velocity", Need::Optional, "/task/body_velocity_goals", [&](ElementReader& r) {
    readCounted(r, "number", "Body", [&](ElementReader& body, std::size_t i) {
      const std::string path = indexed("/task/body_velocity_goals", i);
      VelocityGoal goal;
      goal.source = body.at();
      body.file().record(path, goal.source);
      readGoalBodyName(body, path, goal.body);
      readVelocityGoalParts(body, path, goal, Need::Required);
      task.body_velocity_goals.push_back(goal);
    });
  });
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
  readChild(root, "Foot_bodies", Need::Optional, "/task/foot_bodies", [&](ElementReader& r) {
    readCounted(r, "number", "Body", [&](ElementReader& body, std::size_t i) {
      std::string name;
      body.text("name", name);
      task.foot_bodies.push_back(name);
      body.file().record(indexed("/task/foot_bodies", i), body.at());
    });
  });
  readChild(root, "Key_poses", Need::Optional, "/task/key_poses", [&](ElementReader& r) { readKeyPoses(r, task); });
  readChild(root, "Penalties", Need::Optional, "/task/penalty_mode", [&](ElementReader& r) {
    std::string mode;
    if (r.text("mode", mode, Need::Optional)) {
      if (auto parsed = parsePenaltyMode(mode)) task.penalty_mode = *parsed;
      else
        r.file().error(r.at("mode"),
                       "unknown penalty mode \"" + mode + "\" (expected one of: " + std::string(penaltyModeNames()) + ")");
    }
    r.number("check_interval", task.penalty_check_interval, Need::Optional);
    r.number("per_violation", task.penalty_per_violation, Need::Optional);
    r.file().record("/task/penalty_check_interval", r.at("check_interval"));
    r.file().record("/task/penalty_per_violation", r.at("per_violation"));
  });
}

void writePhenotypeXml(const Task& task, tinyxml2::XMLDocument& document) {
  XMLElement* root = addElement(document, "Phenotype");
  XMLElement* valuation = addElement(*root, "Valuation_parameters");
  XMLElement* steps = addElement(*valuation, "Time_steps");
  steps->SetAttribute("number", static_cast<std::uint64_t>(task.time_steps.size()));
  for (double step : task.time_steps) addNamed(*steps, "Step", "value", xmlNumber(step));
  XMLElement* standard = addElement(*valuation, "Standardizing_values");
  standard->SetAttribute("distance", xmlNumber(task.standard_distance).c_str());
  standard->SetAttribute("velocity", xmlNumber(task.standard_velocity).c_str());
  standard->SetAttribute("energy", xmlNumber(task.standard_energy).c_str());
  XMLElement* joints = addElement(*valuation, "Joints_controlled");
  joints->SetAttribute("number", static_cast<std::uint64_t>(task.controlled_joints.size()));
  for (const std::string& joint : task.controlled_joints) addNamed(*joints, "Joint", "name", joint);

  XMLElement* com_position = addElement(*root, "COM_controlled_in_position");
  com_position->SetAttribute("is_Controlled", xmlBool(task.com_position_controlled));
  if (!(task.com_position_goal == PositionGoal{})) writePositionGoalParts(*com_position, task.com_position_goal);
  XMLElement* positions = addElement(*root, "Bodies_controlled_in_position");
  positions->SetAttribute("number", static_cast<std::uint64_t>(task.body_position_goals.size()));
  for (const PositionGoal& goal : task.body_position_goals) {
    XMLElement* body = addElement(*positions, "Body");
    addNamed(*body, "Name", "value", goal.body);
    writePositionGoalParts(*body, goal);
  }
  XMLElement* com_velocity = addElement(*root, "COM_controlled_in_velocity");
  com_velocity->SetAttribute("is_Controlled", xmlBool(task.com_velocity_controlled));
  if (!(task.com_velocity_goal == VelocityGoal{})) writeVelocityGoalParts(*com_velocity, task.com_velocity_goal);
  XMLElement* velocities = addElement(*root, "Bodies_controlled_in_velocity");
  velocities->SetAttribute("number", static_cast<std::uint64_t>(task.body_velocity_goals.size()));
  for (const VelocityGoal& goal : task.body_velocity_goals) {
    XMLElement* body = addElement(*velocities, "Body");
    addNamed(*body, "Name", "value", goal.body);
    writeVelocityGoalParts(*body, goal);
  }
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
}

}  // namespace gac::io
