#include "core/io/csv_log.hpp"

#include "core/util/number_format.hpp"

#include <system_error>

namespace gac::io {

std::string csvLogHeader(OptimiserKind optimiser) {
  std::string header = "generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds";
  if (optimiser == OptimiserKind::Cmaes) header += ",sigma,restart";
  return header;
}

std::string csvLogLine(const ga::GenerationStats& s, OptimiserKind optimiser) {
  std::string line = std::to_string(s.generation) + ',' + formatNumber(s.best) + ',' + formatNumber(s.mean) +
                     ',' + formatNumber(s.worst) + ',' + formatNumber(s.mutation_probability) + ',' +
                     formatNumber(s.diversity) + ',' + std::to_string(s.evaluations) + ',' +
                     formatNumber(s.seconds);
  if (optimiser == OptimiserKind::Cmaes) line += ',' + formatNumber(s.sigma) + ',' + std::to_string(s.restart);
  return line;
}

CsvLogObserver::CsvLogObserver(std::filesystem::path path, OptimiserKind optimiser)
    : path_(std::move(path)), optimiser_(optimiser) {
  std::error_code error;
  const bool needs_header =
      !std::filesystem::exists(path_, error) || std::filesystem::file_size(path_, error) == 0;
  stream_.open(path_, std::ios::app);
  if (!stream_) {
    diagnostics_.error({path_.string(), 0, ""}, "cannot open the log file for writing");
    return;
  }
  if (needs_header) stream_ << csvLogHeader(optimiser_) << '\n' << std::flush;
}

void CsvLogObserver::onGeneration(const ga::GenerationStats& stats, const ga::Population&) {
  if (!stream_) return;
  stream_ << csvLogLine(stats, optimiser_) << '\n' << std::flush;
  if (!stream_) diagnostics_.error({path_.string(), 0, ""}, "writing the log file failed");
}

}  // namespace gac::io
