#pragma once
// What `gac simulate --json` and `gac bench-sim --json` print, and reading a genome given
// either as {"genome": [...]} or as a plain list of numbers.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/model/vec3.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

struct SimulationReport {
  std::uint64_t state_hash = 0;                        // printed as 16 hex digits
  std::vector<std::pair<std::string, Vec3>> final_positions;  // body name -> world position
  double max_joint_limit_violation_deg = 0.0;
  bool blew_up = false;
  std::string blow_up_reason;
  int non_foot_ground_contacts = 0;
  std::int64_t steps = 0;
  double simulated_seconds = 0.0;
  double wall_seconds = 0.0;
};

struct SimulationBenchReport {
  int evaluations = 0;
  int threads = 0;
  double evaluations_per_second = 0.0;
  double microseconds_per_step = 0.0;  // wall time per physics step, per thread
  double setup_microseconds = 0.0;     // mean world (re)build time
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;                 // summed over the worker threads
  double evaluations_per_cpu_second = 0.0;  // unaffected by other programs sharing the cores
  int blow_ups = 0;
};

/// One JSON object (keys in the order of the struct).
std::string formatSimulationReport(const SimulationReport& report);
/// One JSON object (keys in the order of the struct).
std::string formatSimulationBenchReport(const SimulationBenchReport& report);
/// A genome file: `{"genome": [...]}` or a plain JSON list, numbers in [0,1].
Result<std::vector<double>> readGenomeInput(const std::filesystem::path& path);

}  // namespace gac::io
