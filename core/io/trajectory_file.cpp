#include "core/io/trajectory_file.hpp"

#include <array>
#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/json_reading.hpp"

namespace gac::io {

namespace {

constexpr const char* kFormat = "gac-trajectory";
constexpr double kDegreesPerRadian = 57.295779513082320876798;

nlohmann::ordered_json vec(const Vec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }
nlohmann::ordered_json quat(const Quat& q) { return nlohmann::ordered_json::array({q.x, q.y, q.z, q.w}); }

}  // namespace

std::string formatTrajectory(const sim::Trajectory& trajectory) {
  nlohmann::ordered_json json;
  json["format"] = kFormat;
  json["format_version"] = kTrajectoryFormatVersion;
  json["rate"] = trajectory.rate;
  json["bodies"] = trajectory.body_names;
  json["joints"] = trajectory.joint_names;
  json["frames"] = nlohmann::ordered_json::array();
  for (const sim::SimFrame& frame : trajectory.frames) {
    nlohmann::ordered_json entry;
    entry["time"] = frame.time;
    entry["positions"] = nlohmann::ordered_json::array();
    for (const Vec3& p : frame.positions) entry["positions"].push_back(vec(p));
    entry["orientations"] = nlohmann::ordered_json::array();
    for (const Quat& q : frame.orientations) entry["orientations"].push_back(quat(q));
    entry["com"] = vec(frame.com);
    entry["joint_angles_deg"] = nlohmann::ordered_json::array();
    for (double angle : frame.joint_angles) entry["joint_angles_deg"].push_back(angle * kDegreesPerRadian);
    entry["kinetic_energy"] = frame.kinetic_energy;
    entry["total_kinetic_energy"] = frame.total_kinetic_energy;
    json["frames"].push_back(std::move(entry));
  }
  return json.dump(1) + "\n";
}

Result<sim::Trajectory> parseTrajectory(std::string_view text, const std::string& file) {
  JsonDocumentReader reader(text, file);
  using Failure = Result<sim::Trajectory>;
  if (!reader.ok() || !reader.checkFormat(kFormat, kTrajectoryFormatVersion)) return Failure::failure(reader.diagnostics());
  const Json& root = reader.root();
  sim::Trajectory trajectory;
  reader.numberMember(root, "", "rate", trajectory.rate);
  auto names = [&](const char* key, std::vector<std::string>& out) {
    const Json* list = reader.member(root, "", key);
    if (!list) return;
    if (!list->is_array()) return reader.error(std::string("/") + key, "must be a list of names");
    for (std::size_t i = 0; i < list->size(); ++i) {
      std::string name;
      reader.string((*list)[i], std::string("/") + key + "/" + std::to_string(i), name);
      out.push_back(name);
    }
  };
  names("bodies", trajectory.body_names);
  names("joints", trajectory.joint_names);
  const Json* frames = reader.member(root, "", "frames");
  if (frames && !frames->is_array()) reader.error("/frames", "must be a list");
  else if (frames)
    for (std::size_t f = 0; f < frames->size(); ++f) {
      const std::string at = "/frames/" + std::to_string(f);
      const Json& entry = (*frames)[f];
      sim::SimFrame frame;
      reader.numberMember(entry, at, "time", frame.time);
      auto perBody = [&](const char* key, std::size_t count, auto&& store) {
        const Json* list = reader.member(entry, at, key);
        if (!list) return;
        if (!list->is_array() || list->size() != count)
          return reader.error(at + "/" + key, "must have one entry per " + std::string(count == trajectory.body_names.size() ? "body" : "joint"));
        for (std::size_t i = 0; i < count; ++i) store((*list)[i], at + "/" + key + "/" + std::to_string(i));
      };
      const std::size_t bodies = trajectory.body_names.size();
      const std::size_t joints = trajectory.joint_names.size();
      perBody("positions", bodies, [&](const Json& v, const std::string& p) {
        std::array<double, 3> a{};
        reader.numbers(v, p, a);
        frame.positions.push_back({a[0], a[1], a[2]});
      });
      perBody("orientations", bodies, [&](const Json& v, const std::string& p) {
        std::array<double, 4> a{};
        reader.numbers(v, p, a);
        frame.orientations.push_back({a[0], a[1], a[2], a[3]});
      });
      perBody("kinetic_energy", bodies, [&](const Json& v, const std::string& p) {
        double e = 0;
        reader.number(v, p, e);
        frame.kinetic_energy.push_back(e);
      });
      perBody("joint_angles_deg", joints, [&](const Json& v, const std::string& p) {
        double angle = 0;
        reader.number(v, p, angle);
        frame.joint_angles.push_back(angle / kDegreesPerRadian);
      });
      if (const Json* com = reader.member(entry, at, "com")) {
        std::array<double, 3> a{};
        reader.numbers(*com, at + "/com", a);
        frame.com = {a[0], a[1], a[2]};
      }
      reader.numberMember(entry, at, "total_kinetic_energy", frame.total_kinetic_energy);
      trajectory.frames.push_back(std::move(frame));
    }
  if (reader.diagnostics().hasErrors()) return Failure::failure(reader.diagnostics());
  return Result<sim::Trajectory>(std::move(trajectory));
}

Diagnostics saveTrajectory(const std::filesystem::path& path, const sim::Trajectory& trajectory) {
  return writeFileAtomically(path, formatTrajectory(trajectory));
}

Result<sim::Trajectory> loadTrajectory(const std::filesystem::path& path) {
  return readParsedFile(path, parseTrajectory);
}

}  // namespace gac::io
