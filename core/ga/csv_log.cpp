#include "core/ga/csv_log.hpp"

#include <cstdio>
#include <system_error>

namespace gac::ga {

std::string csvLogHeader() {
  return "generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds";
}

std::string csvLogLine(const GenerationStats& s) {
  char line[512];
  std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%llu,%.17g", s.generation,
                s.best, s.mean, s.worst, s.mutation_probability, s.diversity,
                static_cast<unsigned long long>(s.evaluations), s.seconds);
  return line;
}

CsvLogObserver::CsvLogObserver(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code error;
  const bool needs_header =
      !std::filesystem::exists(path_, error) || std::filesystem::file_size(path_, error) == 0;
  stream_.open(path_, std::ios::app);
  if (!stream_) {
    diagnostics_.error({path_.string(), 0, ""}, "cannot open the log file for writing");
    return;
  }
  if (needs_header) stream_ << csvLogHeader() << '\n' << std::flush;
}

void CsvLogObserver::onGeneration(const GenerationStats& stats, const Population&) {
  if (!stream_) return;
  stream_ << csvLogLine(stats) << '\n' << std::flush;
  if (!stream_) diagnostics_.error({path_.string(), 0, ""}, "writing the log file failed");
}

}  // namespace gac::ga
