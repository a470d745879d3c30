#pragma once
// `gac bench-sim PATH --fidelity`: does a faster physics setting rank genomes as the reference
// setting (1/960 s, 50 solver iterations) does? docs/simulation.md, "Fidelity".

#include <optional>
#include <string>
#include <vector>

namespace gac::cli {

/// The reference every candidate setting is measured against.
inline constexpr double kReferencePhysicsStep = 1.0 / 960.0;
inline constexpr int kReferenceSolverIterations = 50;

/// What a candidate must keep (issue 11's criteria).
inline constexpr double kMinRankCorrelation = 0.95;
inline constexpr double kMaxLimitViolationDeg = 2.0;
inline constexpr double kMaxJointSeparation = 1e-3;  // units
inline constexpr double kMaxBestErrorRatio = 2.0;    // reference error / candidate error

struct FidelityOptions {
  std::string path;
  int genomes = 200;
  int threads = 1;
  std::optional<double> physics_step;      // candidate; default the project's
  std::optional<int> solver_iterations;    // candidate; default the project's
  std::vector<std::string> best_genomes;   // evolved genomes to re-evaluate at the reference
};

/// Runs the comparison, prints it; 0 when every criterion holds, 1 when one fails or the
/// input is bad.
int runFidelity(const FidelityOptions& options);

}  // namespace gac::cli
