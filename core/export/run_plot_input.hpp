#pragma once
// What a run directory gives its plot: log.csv, and for the genes panel the generation
// file's last population and best.genome.json.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/export/run_plot.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

struct RunPlotInput {
  std::vector<RunLogRow> log;
  std::optional<GenesPanelData> genes;  // when asked for
  std::string title;                    // the run's project name
};

/// Reads `run_directory`'s log.csv (and, with `genes`, its generation file and best genome).
Result<RunPlotInput> loadRunPlotInput(const std::filesystem::path& run_directory, bool genes);

}  // namespace gac::exports
