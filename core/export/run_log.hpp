#pragma once
// Reading a run directory's log.csv (written by core/io/csv_log.hpp) for plots.

#include <filesystem>
#include <string_view>
#include <vector>

#include "core/util/diagnostics.hpp"

namespace gac::exports {

/// One generation of log.csv.
struct RunLogRow {
  int generation = 0;
  double best = 0.0;
  double mean = 0.0;
  double worst = 0.0;
  double mutation_probability = 0.0;
  double diversity = 0.0;
};

/// Parses log.csv's text: the header names the columns; generation, best, mean, worst and
/// mutation_probability are required. Every bad line is an error naming `file` and the line.
Result<std::vector<RunLogRow>> parseRunLog(std::string_view text, const std::string& file);
/// Reads and parses a log.csv file.
Result<std::vector<RunLogRow>> readRunLog(const std::filesystem::path& path);

}  // namespace gac::exports
