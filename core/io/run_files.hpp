#pragma once
// The files of a run directory besides the project and the generation file (see
// docs/file-formats.md, "Run directory"): best.genome.json and summary.json.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/diagnostics.hpp"

namespace gac::io {

/// What `gac evolve` found, as summary.json stores it.
struct RunSummary {
  std::uint64_t seed = 0;
  int generations = 0;                       // generations evaluated (the last one's number)
  std::uint64_t evaluations = 0;             // cumulative evaluations of the run
  double best_fitness = 0.0;
  std::vector<double> best_genome;           // genes in [0,1]
  std::vector<std::string> term_names;       // names of best_terms, in order
  std::vector<double> best_terms;
  std::optional<double> final_error_percent; // none when the task has no final position target
  bool blew_up = false;                      // the best individual's physics blew up
  double wall_seconds = 0.0;                 // cumulative over resumed sessions
  double evaluations_per_second = 0.0;
  int threads = 0;
  bool interrupted = false;                  // stopped on request before the GA finished
  friend bool operator==(const RunSummary&, const RunSummary&) = default;
};

/// One valuation as `gac replay --json` prints it.
struct EvaluationReport {
  double fitness = 0.0;
  std::vector<std::string> term_names;
  std::vector<double> terms;
  std::optional<double> final_error_percent;
  bool blew_up = false;
  std::optional<bool> matches_summary;       // replay: equal to summary.json bit for bit
};

/// summary.json's text; doubles round-trip exactly.
std::string formatRunSummary(const RunSummary& summary);
/// Parses summary.json's text; `file` names it in diagnostics.
Result<RunSummary> parseRunSummary(std::string_view text, const std::string& file);
/// Writes summary.json atomically.
Diagnostics writeRunSummary(const std::filesystem::path& path, const RunSummary& summary);
/// Reads summary.json.
Result<RunSummary> readRunSummary(const std::filesystem::path& path);

/// `{"genome": [...]}`; doubles round-trip exactly.
std::string formatGenomeFile(std::span<const double> genome);
/// Parses a genome file's text: a JSON object with "genome", a list of numbers in [0,1].
Result<std::vector<double>> parseGenomeFile(std::string_view text, const std::string& file);
/// Writes a genome file atomically.
Diagnostics writeGenomeFile(const std::filesystem::path& path, std::span<const double> genome);
/// Reads a genome file.
Result<std::vector<double>> readGenomeFile(const std::filesystem::path& path);

/// One JSON object: fitness, terms (name -> value, in order), final_error_percent, blew_up
/// and, when known, matches_summary.
std::string formatEvaluationReport(const EvaluationReport& report);

}  // namespace gac::io
