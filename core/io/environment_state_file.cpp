#include "core/io/environment_state_file.hpp"

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/json_reading.hpp"

namespace gac::io {

namespace {

constexpr const char* kFormat = "gac-environment-state";
// Version 1 had no contacts; it still loads (its contacts are found afresh).
constexpr int kOldestReadableVersion = 1;

nlohmann::ordered_json bodyOrGround(const std::string& name) {
  return name.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(name);
}

// The file's name of every contact point field.
template <typename T>
struct NamedField {
  const char* key;
  T sim::ContactPointState::*field;
};
using P = sim::ContactPointState;
const NamedField<std::array<double, 3>> kVectorFields[] = {
    {"local_point_a", &P::local_point_a}, {"local_point_b", &P::local_point_b}, {"world_point_a", &P::world_point_a},
    {"world_point_b", &P::world_point_b}, {"normal_on_b", &P::normal_on_b},
    {"lateral_direction_1", &P::lateral_direction_1}, {"lateral_direction_2", &P::lateral_direction_2}};
const NamedField<std::array<double, 2>> kPairFields[] = {{"lateral_impulses", &P::lateral_impulses},
                                                         {"contact_motions", &P::contact_motions}};
const NamedField<double> kNumberFields[] = {
    {"distance", &P::distance},         {"friction", &P::friction},
    {"rolling_friction", &P::rolling_friction}, {"spinning_friction", &P::spinning_friction},
    {"restitution", &P::restitution},   {"applied_impulse", &P::applied_impulse},
    {"previous_rhs", &P::previous_rhs}, {"contact_cfm", &P::contact_cfm},
    {"contact_erp", &P::contact_erp},   {"friction_cfm", &P::friction_cfm}};
const NamedField<int> kIntegerFields[] = {{"part_a", &P::part_a},   {"part_b", &P::part_b},
                                          {"index_a", &P::index_a}, {"index_b", &P::index_b},
                                          {"flags", &P::flags},     {"lifetime_steps", &P::lifetime}};

nlohmann::ordered_json pointJson(const sim::ContactPointState& p) {
  nlohmann::ordered_json json;
  for (const auto& f : kVectorFields) json[f.key] = p.*f.field;
  for (const auto& f : kPairFields) json[f.key] = p.*f.field;
  for (const auto& f : kNumberFields) json[f.key] = p.*f.field;
  for (const auto& f : kIntegerFields) json[f.key] = p.*f.field;
  return json;
}

/// A contact's body: a name, or null for the ground (stored as the empty name).
void readBodyOrGround(JsonDocumentReader& reader, const Json& entry, const std::string& at, const char* key,
                      std::string& out) {
  const Json* value = reader.member(entry, at, key);
  if (!value || value->is_null()) return;
  if (reader.string(*value, at + "/" + key, out) && out.empty())
    reader.error(at + "/" + key, "must be a body name, or null for the ground");
}

sim::ContactPointState readPoint(JsonDocumentReader& reader, const Json& entry, const std::string& at) {
  sim::ContactPointState p;
  auto listOf = [&](const auto& f) {
    if (const auto* v = reader.member(entry, at, f.key)) reader.numbers(*v, at + "/" + f.key, p.*f.field);
  };
  for (const auto& f : kVectorFields) listOf(f);
  for (const auto& f : kPairFields) listOf(f);
  for (const auto& f : kNumberFields) reader.numberMember(entry, at, f.key, p.*f.field);
  for (const auto& f : kIntegerFields) reader.integerMember(entry, at, f.key, p.*f.field);
  return p;
}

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
    entry["hold_angle_rad"] = joint.hold_angle;
    json["joints"].push_back(std::move(entry));
  }
  json["contacts"] = nlohmann::ordered_json::array();
  for (const sim::ContactState& contact : state.contacts) {
    nlohmann::ordered_json entry;
    entry["body_a"] = bodyOrGround(contact.body_a);
    entry["body_b"] = bodyOrGround(contact.body_b);
    entry["points"] = nlohmann::ordered_json::array();
    for (const sim::ContactPointState& point : contact.points) entry["points"].push_back(pointJson(point));
    json["contacts"].push_back(std::move(entry));
  }
  return json.dump(2) + "\n";
}

Result<sim::EnvironmentState> parseEnvironmentState(std::string_view text, const std::string& file) {
  JsonDocumentReader reader(text, file);
  using Failure = Result<sim::EnvironmentState>;
  int version = 0;
  if (!reader.ok() || !reader.checkFormat(kFormat, kOldestReadableVersion, kEnvironmentStateFormatVersion, version))
    return Failure::failure(reader.diagnostics());
  const Json& root = reader.root();
  sim::EnvironmentState state;
  reader.numberMember(root, "", "time", state.time);
  auto list = [&](const char* key) -> const Json* {
    const Json* items = reader.member(root, "", key);
    if (items && !items->is_array()) {
      reader.error(std::string("/") + key, "must be a list");
      return nullptr;
    }
    return items;
  };
  if (const Json* bodies = list("bodies"))
    for (std::size_t i = 0; i < bodies->size(); ++i) {
      const std::string at = "/bodies/" + std::to_string(i);
      const Json& entry = (*bodies)[i];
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
  if (const Json* joints = list("joints"))
    for (std::size_t i = 0; i < joints->size(); ++i) {
      const std::string at = "/joints/" + std::to_string(i);
      const Json& entry = (*joints)[i];
      sim::JointState joint;
      if (const auto* name = reader.member(entry, at, "name")) reader.string(*name, at + "/name", joint.name);
      reader.numberMember(entry, at, "angle_rad", joint.angle);
      reader.numberMember(entry, at, "velocity_rad_per_s", joint.velocity);
      joint.hold_angle = joint.angle;  // files that predate it held the angle they start at
      if (entry.is_object() && entry.contains("hold_angle_rad")) reader.numberMember(entry, at, "hold_angle_rad", joint.hold_angle);
      state.joints.push_back(std::move(joint));
    }
  if (version >= 2)
    if (const Json* contacts = list("contacts"))
      for (std::size_t i = 0; i < contacts->size(); ++i) {
        const std::string at = "/contacts/" + std::to_string(i);
        const Json& entry = (*contacts)[i];
        sim::ContactState contact;
        readBodyOrGround(reader, entry, at, "body_a", contact.body_a);
        readBodyOrGround(reader, entry, at, "body_b", contact.body_b);
        const Json* points = reader.member(entry, at, "points");
        if (points && (!points->is_array() || points->empty() || points->size() > sim::kMaxContactPoints))
          reader.error(at + "/points", "must be a list of 1 to " + std::to_string(sim::kMaxContactPoints) + " points");
        else if (points)
          for (std::size_t p = 0; p < points->size(); ++p)
            contact.points.push_back(readPoint(reader, (*points)[p], at + "/points/" + std::to_string(p)));
        state.contacts.push_back(std::move(contact));
      }
  if (reader.diagnostics().hasErrors()) return Failure::failure(reader.diagnostics());
  return Result<sim::EnvironmentState>(std::move(state));
}

Diagnostics saveEnvironmentState(const std::filesystem::path& path, const sim::EnvironmentState& state) {
  return writeFileAtomically(path, formatEnvironmentState(state));
}

Result<sim::EnvironmentState> loadEnvironmentState(const std::filesystem::path& path) {
  return readParsedFile(path, parseEnvironmentState);
}

}  // namespace gac::io
