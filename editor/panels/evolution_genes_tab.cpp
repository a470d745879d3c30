// The Evolution panel's Genes tab: a slider for every gene of the shown individual,
// grouped by joint and time step, in real units (amplitude and phase in degrees, frequency
// in rad/s, through the gene ranges). A change is re-simulated on the preview worker and
// played; "Inject into population" hands the genome to the run; a lock holds a gene fixed.

#include <imgui.h>

#include <cstdio>
#include <map>
#include <string>

#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

/// One gene's row: what it is, its slider and its lock. Scripts find the slider as
/// "Gene N" and the lock as "Lock gene N" (N = genome index).
void drawGeneRow(EvolutionWorkspace& workspace, const GeneInfo& gene) {
  const double value = workspace.shownGenome()[gene.index];
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(geneKindName(gene.kind));
  ImGui::TableNextColumn();
  ImGui::PushID(static_cast<int>(gene.index));
  float real = static_cast<float>(geneToRealUnits(gene, value));
  char format[32];
  std::snprintf(format, sizeof format, "%%.2f %s", geneUnit(gene.kind));
  ImGui::SetNextItemWidth(-1.0f);
  float low = static_cast<float>(std::min(gene.min, gene.max)), high = static_cast<float>(std::max(gene.min, gene.max));
  if (ImGui::SliderFloat("##value", &real, low, high, format)) {
    workspace.setGene(gene.index, geneFromRealUnits(gene, real));
    // A locked gene stays locked, at its new value.
    if (workspace.geneLocked(gene.index)) workspace.setGeneLocked(gene.index, true);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Gene %zu = %.4f of its range [%.2f, %.2f] %s", gene.index, value,
                                                gene.min, gene.max, geneUnit(gene.kind));
  std::string name = "Gene " + std::to_string(gene.index);
  gui::recordLastItem(name.c_str());
  ImGui::TableNextColumn();
  bool locked = workspace.geneLocked(gene.index);
  if (ImGui::Checkbox("##lock", &locked)) workspace.setGeneLocked(gene.index, locked);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(locked ? "Locked: the GA keeps this gene at its value" : "Lock this gene in the GA");
  std::string lock_name = "Lock gene " + std::to_string(gene.index);
  gui::recordLastItem(lock_name.c_str());
  ImGui::PopID();
}

}  // namespace

void drawEvolutionGenesTab(EvolutionWorkspace& workspace) {
  if (workspace.shownGenome().empty()) {
    ImGui::TextDisabled("Start an evolution: the genes of the individual shown appear here.");
    return;
  }
  const std::string what = shownIndividualName(workspace);
  // Two lines whatever the state, so that the sliders below never move under the mouse.
  ImGui::Text("Genes of %s", what.c_str());
  const auto* snapshot = workspace.snapshot();
  if (workspace.previewPending()) {
    ImGui::TextDisabled("Fitness: simulating...");
  } else if (workspace.shownResult() && snapshot && workspace.shown() != ShownIndividual::Best) {
    // Compared with the run's best (lower is better).
    const double fitness = workspace.shownResult()->fitness, best = snapshot->best_result.fitness;
    ImGui::Text("Fitness %.5g, the best's %.5g: %s", fitness, best,
                fitness < best ? "better" : fitness == best ? "the same" : "worse");
  } else if (workspace.shownResult()) {
    ImGui::Text("Fitness %.5g (lower is better)", workspace.shownResult()->fitness);
  } else {
    ImGui::TextDisabled("Fitness: not known yet");
  }
  ImGui::BeginDisabled(!workspace.running());
  bool inject = gui::button("Inject into population");
  ImGui::EndDisabled();
  if (inject && workspace.running()) workspace.injectShown();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Put this genome in place of the worst individual of the run");
  ImGui::SameLine();
  if (gui::button("Show best")) workspace.showBest();
  if (workspace.injectedCount() > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("%d injected", workspace.injectedCount());
  }
  ImGui::Separator();

  // Group the genes: one tree node per joint, one table per time step inside it.
  std::map<std::size_t, std::vector<const GeneInfo*>> by_joint;
  for (const GeneInfo& gene : workspace.genes()) by_joint[gene.joint_slot].push_back(&gene);
  ImGui::BeginChild("GeneSliders");
  for (const auto& [slot, genes] : by_joint) {
    if (!ImGui::TreeNodeEx(genes.front()->joint.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
    std::size_t step = static_cast<std::size_t>(-1);
    bool table_open = false;
    for (const GeneInfo* gene : genes) {
      if (gene->step != step) {
        if (table_open) ImGui::EndTable();
        step = gene->step;
        ImGui::TextDisabled("Time step %zu", step + 1);
        std::string table_id = "Genes of step " + std::to_string(step);
        table_open = ImGui::BeginTable(table_id.c_str(), 3, ImGuiTableFlags_SizingStretchProp);
        if (table_open) {
          ImGui::TableSetupColumn("parameter", ImGuiTableColumnFlags_WidthFixed, 80.0f);
          ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
          ImGui::TableSetupColumn("lock", ImGuiTableColumnFlags_WidthFixed, 26.0f);
        }
      }
      if (table_open) drawGeneRow(workspace, *gene);
    }
    if (table_open) ImGui::EndTable();
    ImGui::TreePop();
  }
  ImGui::EndChild();
}

}  // namespace gac::editor
