#include "core/io/environment_state_file.hpp"

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/json_reading.hpp"

namespace gac::io {

namespace {

constexpr const char* kFormat = "gac-environment-state";

}  // namespace

std::string formatEnvironmentState(const sim::EnvironmentState& state) {
  nlohmann::ordered_json json;
  json["format"] = kFormat;
  json["format_version"] = kEnvironmentStateFormatVersion;
  json["time"] = state.time;
  json["bodies"] = nlohmann::ordered_json::array();
  for (const sim::BodyState& body : state.bodies) {
    nlohmann::ordered_json entry;
    entry["name"] = body.name;
    entry["com_position"] = body.com_position;
    entry["orientation"] = body.orientation;
    entry["linear_velocity"] = body.linear_velocity;
    entry["angular_velocity_rad_per_s"] = body.angular_velocity;
    json["bodies"].push_back(std::move(entry));
  }
  json["joints"] = nlohmann::ordered_json::array();
  for (const sim::JointState& joint : state.joints) {
    nlohmann::ordered_json entry;
    entry["name"] = joint.name;
    entry["angle_rad"] = joint.angle;
    entry["velocity_rad_per_s"] = joint.velocity;
    json["joints"].push_back(std::move(entry));
  }
  return json.dump(2) + "\n";
}

Result<sim::EnvironmentState> parseEnvironmentState(std::string_view text, const std::string& file) {
  JsonDocumentReader reader(text, file);
  using Failure = Result<sim::EnvironmentState>;
  if (!reader.ok() || !reader.checkFormat(kFormat, kEnvironmentStateFormatVersion))
    return Failure::failure(reader.diagnostics());
  const nlohmann::json& root = reader.root();
  sim::EnvironmentState state;
  reader.numberMember(root, "", "time", state.time);
  auto list = [&](const char* key) -> const nlohmann::json* {
    const nlohmann::json* items = reader.member(root, "", key);
    if (items && !items->is_array()) {
      reader.error(std::string("/") + key, "must be a list");
      return nullptr;
    }
    return items;
  };
  if (const nlohmann::json* bodies = list("bodies"))
    for (std::size_t i = 0; i < bodies->size(); ++i) {
      const std::string at = "/bodies/" + std::to_string(i);
      const nlohmann::json& entry = (*bodies)[i];
      sim::BodyState body;
      if (const auto* name = reader.member(entry, at, "name")) reader.string(*name, at + "/name", body.name);
      if (const auto* v = reader.member(entry, at, "com_position")) reader.numbers(*v, at + "/com_position", body.com_position);
      if (const auto* v = reader.member(entry, at, "orientation")) reader.numbers(*v, at + "/orientation", body.orientation);
      if (const auto* v = reader.member(entry, at, "linear_velocity"))
        reader.numbers(*v, at + "/linear_velocity", body.linear_velocity);
      if (const auto* v = reader.member(entry, at, "angular_velocity_rad_per_s"))
        reader.numbers(*v, at + "/angular_velocity_rad_per_s", body.angular_velocity);
      state.bodies.push_back(std::move(body));
    }
  if (const nlohmann::json* joints = list("joints"))
    for (std::size_t i = 0; i < joints->size(); ++i) {
      const std::string at = "/joints/" + std::to_string(i);
      const nlohmann::json& entry = (*joints)[i];
      sim::JointState joint;
      if (const auto* name = reader.member(entry, at, "name")) reader.string(*name, at + "/name", joint.name);
      reader.numberMember(entry, at, "angle_rad", joint.angle);
      reader.numberMember(entry, at, "velocity_rad_per_s", joint.velocity);
      state.joints.push_back(std::move(joint));
    }
  if (reader.diagnostics().hasErrors()) return Failure::failure(reader.diagnostics());
  return Result<sim::EnvironmentState>(std::move(state));
}

Diagnostics saveEnvironmentState(const std::filesystem::path& path, const sim::EnvironmentState& state) {
  return writeFileAtomically(path, formatEnvironmentState(state));
}

Result<sim::EnvironmentState> loadEnvironmentState(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return Result<sim::EnvironmentState>::failure(text.diagnostics());
  return parseEnvironmentState(text.value(), path.string());
}

}  // namespace gac::io
