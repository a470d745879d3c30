#include "core/io/simulation_report.hpp"

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/run_files.hpp"
#include "core/util/hashing.hpp"

namespace gac::io {

std::string formatSimulationReport(const SimulationReport& report) {
  nlohmann::ordered_json json;
  json["state_hash"] = toHex(report.state_hash);
  json["final_positions"] = nlohmann::ordered_json::object();
  for (const auto& [name, p] : report.final_positions) json["final_positions"][name] = {p.x, p.y, p.z};
  json["max_joint_limit_violation_deg"] = report.max_joint_limit_violation_deg;
  json["blew_up"] = report.blew_up;
  json["blow_up_reason"] = report.blow_up_reason;
  json["non_foot_ground_contacts"] = report.non_foot_ground_contacts;
  json["steps"] = report.steps;
  json["simulated_seconds"] = report.simulated_seconds;
  json["wall_seconds"] = report.wall_seconds;
  return json.dump(2) + "\n";
}

std::string formatSimulationBenchReport(const SimulationBenchReport& report) {
  nlohmann::ordered_json json;
  json["evaluations"] = report.evaluations;
  json["threads"] = report.threads;
  json["evaluations_per_second"] = report.evaluations_per_second;
  json["microseconds_per_step"] = report.microseconds_per_step;
  json["setup_microseconds"] = report.setup_microseconds;
  json["wall_seconds"] = report.wall_seconds;
  json["cpu_seconds"] = report.cpu_seconds;
  json["evaluations_per_cpu_second"] = report.evaluations_per_cpu_second;
  json["blow_ups"] = report.blow_ups;
  return json.dump(2) + "\n";
}

Result<std::vector<double>> readGenomeInput(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return Result<std::vector<double>>::failure(text.diagnostics());
  const std::string& contents = text.value();
  const auto first = contents.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || contents[first] != '[') return parseGenomeFile(contents, path.string());
  // A plain list: wrap it so the one genome parser checks it.
  auto genome = parseGenomeFile("{\"genome\": " + contents + "}", path.string());
  return genome;
}

}  // namespace gac::io
