// The Evolution panel's plots, all drawn by gui::plot: best and mean fitness, the mutation
// probability (CMA-ES: its step size sigma) per generation, and every gene of the best
// individual over the generations (thesis fig. 5.13) with one gene highlighted.

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "editor/gui/plot.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

constexpr float kFitnessPlotHeight = 150.0f;
constexpr float kSmallPlotHeight = 90.0f;
constexpr float kGenePlotHeight = 170.0f;
const ImU32 kBestColour = IM_COL32(102, 209, 128, 255);
const ImU32 kMeanColour = IM_COL32(92, 153, 242, 255);
const ImU32 kMutationColour = IM_COL32(242, 166, 77, 255);
const ImU32 kHighlightColour = IM_COL32(255, 220, 90, 255);

/// A colour per gene that tells neighbours apart (golden-angle hues).
ImU32 geneColour(std::size_t index) {
  float r = 0, g = 0, b = 0;
  ImGui::ColorConvertHSVtoRGB(std::fmod(static_cast<float>(index) * 0.618034f, 1.0f), 0.45f, 0.9f, r, g, b);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, 1.0f));
}

std::vector<double> asDoubles(const std::vector<int>& values) { return {values.begin(), values.end()}; }

/// "hip, step 1, amplitude" for the gene picker and the plot's readout.
std::string geneName(const GeneInfo& gene) {
  return gene.joint + ", step " + std::to_string(gene.step + 1) + ", " + geneKindName(gene.kind);
}

void drawGenePlot(const EvolutionWorkspace& workspace, const evolution::EvolutionHistory& history,
                  const std::vector<double>& generations) {
  const auto& genes = workspace.genes();
  if (genes.empty()) return;
  // The highlighted gene is the plot's own choice, kept like its zoom (ImGui state storage).
  ImGuiStorage& storage = *ImGui::GetStateStorage();
  const ImGuiID key = ImGui::GetID("highlighted gene");
  std::size_t highlighted = std::min<std::size_t>(static_cast<std::size_t>(storage.GetInt(key, 0)), genes.size() - 1);
  ImGui::SetNextItemWidth(-120.0f);
  if (ImGui::BeginCombo("Highlighted gene", geneName(genes[highlighted]).c_str())) {
    for (std::size_t i = 0; i < genes.size(); ++i)
      if (ImGui::Selectable(geneName(genes[i]).c_str(), i == highlighted)) highlighted = i;
    ImGui::EndCombo();
  }
  gui::recordLastItem("Highlighted gene");
  storage.SetInt(key, static_cast<int>(highlighted));
  const GeneInfo& chosen = genes[highlighted];
  const std::vector<double>& latest = history.best_genome.back();
  if (chosen.index < latest.size())
    ImGui::TextDisabled("latest %.2f %s (gene value %.3f of its range)", geneToRealUnits(chosen, latest[chosen.index]),
                        geneUnit(chosen.kind), latest[chosen.index]);

  // One column of values per gene (the history holds one genome per generation).
  std::vector<std::vector<double>> columns(genes.size());
  for (std::size_t g = 0; g < genes.size(); ++g) {
    columns[g].reserve(history.best_genome.size());
    for (const auto& genome : history.best_genome)
      columns[g].push_back(genes[g].index < genome.size() ? genome[genes[g].index] : 0.0);
  }
  std::vector<gui::PlotLine> lines;
  for (std::size_t g = 0; g < genes.size(); ++g) {
    const bool is_chosen = g == highlighted;
    lines.push_back({geneName(genes[g]), columns[g], is_chosen ? kHighlightColour : geneColour(g), is_chosen, is_chosen});
  }
  gui::PlotOptions options;
  options.height = kGenePlotHeight;
  options.log_scale_allowed = false;
  options.fixed_y = true;
  gui::plot("Genes plot", generations, lines, options);
}

}  // namespace

void drawEvolutionPlots(const EvolutionWorkspace& workspace) {
  gui::sectionTitle("Progress", "Drag across a plot to zoom into those generations, Ctrl+wheel zooms, right-drag "
                                "pans, double-click or Fit shows all. Lower fitness is better.");
  const auto* snapshot = workspace.snapshot();
  if (!snapshot || !snapshot->history || snapshot->history->generation.empty()) {
    ImGui::TextDisabled("Plots appear after the first generation.");
    return;
  }
  const evolution::EvolutionHistory& history = *snapshot->history;
  const std::vector<double> generations = asDoubles(history.generation);

  gui::PlotOptions fitness;
  fitness.height = kFitnessPlotHeight;
  gui::plot("Fitness plot", generations,
            {{"Best fitness", history.best_fitness, kBestColour}, {"Mean fitness", history.mean_fitness, kMeanColour}},
            fitness);

  gui::PlotOptions small;
  small.height = kSmallPlotHeight;
  if (snapshot->settings.optimiser == OptimiserKind::Cmaes && !history.sigma.empty()) {
    gui::plot("Sigma plot", generations, {{"Sigma", history.sigma, kMutationColour}}, small);
  } else {
    small.fixed_y = true;
    gui::plot("Mutation plot", generations, {{"Mutation probability", history.mutation_probability, kMutationColour}},
              small);
  }

  if (!ImGui::CollapsingHeader("Genes of the best over generations", ImGuiTreeNodeFlags_DefaultOpen)) return;
  gui::recordLastItem("Genes of the best over generations");
  drawGenePlot(workspace, history, generations);
}

}  // namespace gac::editor
