// The Evolution panel's Population tab: the current generation, best first, with its
// fitness terms. Clicking a row plays that individual (re-simulated on the preview worker).

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

constexpr int kMostTermColumns = 6;  // more terms than this do not fit the panel's width
const ImVec4 kInjectedColour(0.95f, 0.80f, 0.35f, 1.0f);

/// A valuation term in words (core/fitness/valuation_plan.cpp names them).
std::string termInWords(const std::string& name) {
  if (name.rfind("position:", 0) == 0) return "position error of " + name.substr(9);
  if (name.rfind("velocity:", 0) == 0) return "velocity error of " + name.substr(9);
  if (name.rfind("keypose[", 0) == 0) return "key-pose error " + name.substr(7);
  if (name == "path_penalty") return "left the allowed path";
  if (name == "velocity_penalty") return "velocity limits broken";
  if (name == "fall_penalty") return "fell over";
  if (name == "energy") return "energy used";
  if (name == "blow_up") return "physics blew up";
  return name;
}

}  // namespace

void drawEvolutionPopulationTab(EvolutionWorkspace& workspace) {
  const auto* snapshot = workspace.snapshot();
  if (!snapshot) {
    ImGui::TextDisabled("The population appears after the first generation.");
    return;
  }
  ImGui::Text("Generation %d, %zu individuals. Click a row to play it.", snapshot->stats.generation,
              snapshot->population.size());
  ImGui::TextDisabled("Fitness is the sum of the terms right of it: lower is better, 0 reaches every goal.");
  const int terms = std::min(static_cast<int>(snapshot->term_names.size()), kMostTermColumns);
  ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                          ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("Population", 2 + terms, flags, ImVec2(0.0f, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  ImGui::TableSetupColumn("Rank");
  ImGui::TableSetupColumn("Fitness (lower is better)");
  std::vector<std::string> headers;
  headers.reserve(static_cast<std::size_t>(terms));
  for (int t = 0; t < terms; ++t) headers.push_back(termInWords(snapshot->term_names[static_cast<std::size_t>(t)]));
  for (const std::string& header : headers) ImGui::TableSetupColumn(header.c_str());
  ImGui::TableHeadersRow();

  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(snapshot->population.size()));
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const evolution::PopulationRow& individual = snapshot->population[static_cast<std::size_t>(row)];
      bool shown = row == 0 ? workspace.shown() == ShownIndividual::Best
                            : workspace.shown() == ShownIndividual::PopulationRow &&
                                  workspace.shownRow() == static_cast<std::size_t>(row);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char label[32];
      std::snprintf(label, sizeof label, "%d##row", row + 1);
      if (ImGui::Selectable(label, shown, ImGuiSelectableFlags_SpanAllColumns))
        workspace.showPopulationRow(static_cast<std::size_t>(row));
      // Scripts click rows as "Population row N".
      std::string name = "Population row " + std::to_string(row + 1);
      gui::recordLastItem(name.c_str());
      if (workspace.injected(individual.genome)) {
        ImGui::SameLine();
        ImGui::TextColored(kInjectedColour, "injected");
        gui::recordLastItem(("Injected row " + std::to_string(row + 1)).c_str());
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.5g", individual.fitness);
      for (int t = 0; t < terms; ++t) {
        ImGui::TableNextColumn();
        if (static_cast<std::size_t>(t) < individual.terms.size())
          ImGui::Text("%.4g", individual.terms[static_cast<std::size_t>(t)]);
      }
    }
  }
  ImGui::EndTable();
}

}  // namespace gac::editor
