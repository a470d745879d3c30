// The Evolution panel: a tab bar over the run, its population, the shown individual's genes
// and the GA settings. Drawn in place of the inspector while state.show_evolution is set.

#include <imgui.h>

#include "editor/evolution/evolution_hooks.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

std::string shownIndividualName(const EvolutionWorkspace& workspace) {
  switch (workspace.shown()) {
    case ShownIndividual::Best: return "the best";
    case ShownIndividual::PopulationRow: return "population row " + std::to_string(workspace.shownRow() + 1);
    case ShownIndividual::Tweaked: return "the tweaked genome";
    case ShownIndividual::Loaded: return workspace.loadedLabel();
  }
  return {};
}

void drawEvolutionPanel(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  if (!ImGui::BeginTabBar("EvolutionTabs")) return;
  if (gui::beginTabItem("Run")) {
    drawEvolutionRunTab(state, workspace);
    ImGui::EndTabItem();
  }
  if (gui::beginTabItem("Population")) {
    drawEvolutionPopulationTab(workspace);
    ImGui::EndTabItem();
  }
  if (gui::beginTabItem("Genes")) {
    drawEvolutionGenesTab(workspace);
    ImGui::EndTabItem();
  }
  if (gui::beginTabItem("Settings")) {
    drawEvolutionSettingsTab(state, workspace);
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace gac::editor
