#pragma once
// The run log (the thesis' GA_log.txt) as CSV, one line per generation:
// generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds
// and for CMA-ES two more columns: sigma,restart (its mutation_probability is 0).

#include <filesystem>
#include <fstream>
#include <string>

#include "core/ga/generation_observer.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// The CSV header line (without newline).
std::string csvLogHeader(OptimiserKind optimiser = OptimiserKind::Ga);
/// One CSV line (without newline); doubles in the shortest text that reads back exactly.
std::string csvLogLine(const ga::GenerationStats& stats, OptimiserKind optimiser = OptimiserKind::Ga);

/// Appends one line per generation to a CSV file, flushed at once so a crash loses at most
/// the line being written. A new or empty file gets the header first; an existing log (a
/// resumed run) is continued.
class CsvLogObserver : public ga::GenerationObserver {
 public:
  explicit CsvLogObserver(std::filesystem::path path, OptimiserKind optimiser = OptimiserKind::Ga);
  void onGeneration(const ga::GenerationStats& stats, const ga::Population& population) override;
  /// Problems opening or writing the file so far (the run goes on without the log).
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  std::filesystem::path path_;
  OptimiserKind optimiser_;
  std::ofstream stream_;
  Diagnostics diagnostics_;
};

}  // namespace gac::io
