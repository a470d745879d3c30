// The Evolution panel's plots: best and mean fitness and the mutation probability (CMA-ES: its
// step size sigma) per generation, and every gene of the best individual over the generations
// (thesis fig. 5.13).

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

constexpr float kPlotHeight = 64.0f;
constexpr float kGenePlotHeight = 30.0f;
const ImVec4 kBestColour(0.40f, 0.82f, 0.50f, 1.0f);
const ImVec4 kMeanColour(0.36f, 0.60f, 0.95f, 1.0f);
const ImVec4 kMutationColour(0.95f, 0.65f, 0.30f, 1.0f);
const ImVec4 kGeneColour(0.80f, 0.70f, 0.95f, 1.0f);

float valueAt(void* data, int index) {
  const auto& values = *static_cast<const std::vector<double>*>(data);
  return static_cast<float>(values[static_cast<std::size_t>(index)]);
}

/// One gene's value in the best genome of each generation.
struct GeneSeries {
  const std::vector<std::vector<double>>* genomes;
  std::size_t gene;
};

float geneAt(void* data, int index) {
  const auto& series = *static_cast<const GeneSeries*>(data);
  const std::vector<double>& genome = (*series.genomes)[static_cast<std::size_t>(index)];
  return series.gene < genome.size() ? static_cast<float>(genome[series.gene]) : 0.0f;
}

/// A line plot of `values` over the generations, labelled with the latest value.
void plotSeries(const char* label, const std::vector<double>& values, ImVec4 colour, float min, float max) {
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s  %.5g", label, values.empty() ? 0.0 : values.back());
  ImGui::PushStyleColor(ImGuiCol_PlotLines, colour);
  ImGui::SetNextItemWidth(-FLT_MIN);  // PlotLines takes the item width for a zero graph width
  ImGui::PlotLines((std::string("##") + label).c_str(), valueAt, const_cast<std::vector<double>*>(&values),
                   static_cast<int>(values.size()), 0, overlay, min, max, ImVec2(0.0f, kPlotHeight));
  ImGui::PopStyleColor();
  gui::recordLastItem(label);
}

/// One vertical scale for best and mean so that the two plots compare at a glance.
void fitnessScale(const evolution::EvolutionHistory& history, float& min, float& max) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (double v : history.best_fitness) low = std::min(low, v), high = std::max(high, v);
  for (double v : history.mean_fitness) low = std::min(low, v), high = std::max(high, v);
  if (!(low <= high)) low = 0.0, high = 1.0;
  if (high - low < 1e-9) high = low + 1e-3;
  min = static_cast<float>(low);
  max = static_cast<float>(high + (high - low) * 0.05);
}

}  // namespace

void drawEvolutionPlots(const EvolutionWorkspace& workspace) {
  gui::sectionTitle("Progress");
  const auto* snapshot = workspace.snapshot();
  if (!snapshot || !snapshot->history || snapshot->history->generation.empty()) {
    ImGui::TextDisabled("Plots appear after the first generation.");
    return;
  }
  const evolution::EvolutionHistory& history = *snapshot->history;
  float min = 0.0f, max = 1.0f;
  fitnessScale(history, min, max);
  plotSeries("Best fitness", history.best_fitness, kBestColour, min, max);
  plotSeries("Mean fitness", history.mean_fitness, kMeanColour, min, max);
  if (snapshot->settings.optimiser == OptimiserKind::Cmaes && !history.sigma.empty()) {
    const double highest = *std::max_element(history.sigma.begin(), history.sigma.end());
    plotSeries("Sigma", history.sigma, kMutationColour, 0.0f, static_cast<float>(highest > 0 ? highest * 1.05 : 1.0));
  } else {
    plotSeries("Mutation probability", history.mutation_probability, kMutationColour, 0.0f, 1.0f);
  }

  if (!ImGui::CollapsingHeader("Genes of the best over generations", ImGuiTreeNodeFlags_DefaultOpen)) return;
  gui::recordLastItem("Genes of the best over generations");
  const auto& genes = workspace.genes();
  ImGui::PushStyleColor(ImGuiCol_PlotLines, kGeneColour);
  for (const GeneInfo& gene : genes) {
    if (gene.kind == GeneKind::Amplitude) {  // each joint's triple of one time step
      ImGui::TextDisabled("%s, time step %zu", gene.joint.c_str(), gene.step + 1);
    }
    GeneSeries series{&history.best_genome, gene.index};
    const std::vector<double>& latest = history.best_genome.back();
    double value = gene.index < latest.size() ? latest[gene.index] : 0.0;
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s  %.1f %s", geneKindName(gene.kind), geneToRealUnits(gene, value),
                  geneUnit(gene.kind));
    ImGui::PushID(static_cast<int>(gene.index));
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::PlotLines("##gene", geneAt, &series, static_cast<int>(history.best_genome.size()), 0, overlay, 0.0f, 1.0f,
                     ImVec2(0.0f, kGenePlotHeight));
    ImGui::PopID();
  }
  ImGui::PopStyleColor();
}

}  // namespace gac::editor
