#include "core/export/run_plot_input.hpp"

#include <system_error>

#include "core/evolution/run_directory.hpp"
#include "core/io/generation_file.hpp"
#include "core/io/project_files.hpp"
#include "core/io/run_files.hpp"

namespace gac::exports {

Result<RunPlotInput> loadRunPlotInput(const std::filesystem::path& run_directory, bool genes) {
  using InputResult = Result<RunPlotInput>;
  const evolution::RunDirectory run{run_directory};
  Diagnostics diagnostics;
  std::error_code error;
  if (!std::filesystem::is_regular_file(run.log(), error)) {
    diagnostics.error({run_directory.string(), 0, ""},
                      "a plot needs a run directory (written by gac evolve or the editor) with a log.csv");
    return InputResult::failure(diagnostics);
  }
  auto log = readRunLog(run.log());
  diagnostics.append(log.diagnostics());
  if (!log) return InputResult::failure(diagnostics);
  RunPlotInput input;
  input.log = std::move(log).value();
  if (auto project = io::loadProject(run.project())) input.title = project->name;
  if (genes) {
    GenesPanelData panel;
    auto generation = io::readGenerationFile(run.generationFile());
    diagnostics.append(generation.diagnostics());
    if (!generation) return InputResult::failure(diagnostics);
    for (const ga::Individual& individual : generation->population.individuals)
      panel.population.push_back(individual.genome);
    auto best = io::readGenomeFile(run.bestGenome());
    if (best) panel.best = std::move(best).value();
    else if (!generation->population.empty()) panel.best = generation->population.best().genome;
    input.genes = std::move(panel);
  }
  return InputResult(std::move(input), diagnostics);
}

}  // namespace gac::exports
