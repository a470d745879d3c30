#include "core/export/csv_export.hpp"

#include "core/io/atomic_write.hpp"
#include "core/util/number_format.hpp"
#include "core/util/vec_math.hpp"

namespace gac::exports {

namespace {

/// A header cell: names with a comma or a quote are quoted, as RFC 4180 has it.
std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string formatAnimationCsv(const sim::Model& model, const sim::Trajectory& trajectory, double unit_scale) {
  std::string text = "time";
  for (const sim::ModelHinge& hinge : model.hinges) text += "," + cell(hinge.name + "_deg");
  for (const sim::ModelBody& body : model.bodies)
    for (const char* suffix : {"_x", "_y", "_z", "_qx", "_qy", "_qz", "_qw"}) text += "," + cell(body.name + suffix);
  text += ",com_x,com_y,com_z\n";
  for (const sim::SimFrame& frame : trajectory.frames) {
    text += formatNumber(frame.time);
    for (double angle : frame.joint_angles) text += "," + formatNumber(degrees(angle));
    for (std::size_t b = 0; b < frame.positions.size(); ++b) {
      const Vec3& p = frame.positions[b];
      const Quat& q = frame.orientations[b];
      for (double v : {p.x * unit_scale, p.y * unit_scale, p.z * unit_scale}) text += "," + formatNumber(v);
      for (double v : {q.x, q.y, q.z, q.w}) text += "," + formatNumber(v);
    }
    for (double v : {frame.com.x * unit_scale, frame.com.y * unit_scale, frame.com.z * unit_scale})
      text += "," + formatNumber(v);
    text += "\n";
  }
  return text;
}

Diagnostics writeAnimationCsv(const std::filesystem::path& path, const sim::Model& model,
                              const sim::Trajectory& trajectory, double unit_scale) {
  return io::writeFileAtomically(path, formatAnimationCsv(model, trajectory, unit_scale));
}

}  // namespace gac::exports
