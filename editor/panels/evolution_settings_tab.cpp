// The Evolution panel's Settings tab: the optimiser (the thesis' GA or CMA-ES), every setting
// of the chosen one and the gene ranges (global and per joint). They are part of the document
// (undoable, saved); while an evolution runs, search changes reach it from the next generation
// on (CMA-ES's population and step size at its next restart). The optimiser, gene ranges and
// the seed shape the run itself and take effect at the next Start.

#include <imgui.h>

#include <cstdint>
#include <string>

#include "core/model/settings_validation.hpp"
#include "core/model/genome_layout.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

const ImVec4 kErrorColour(0.95f, 0.45f, 0.40f, 1.0f);

bool editFraction(const char* label, double& value) { return gui::editDouble(label, value, 0.005f, 0.0, 1.0); }

/// Min and max of one gene range, side by side.
bool editRange(const char* label, GeneRange& range, float speed, const char* format) {
  double values[2] = {range.min, range.max};
  if (!ImGui::DragScalarN(label, ImGuiDataType_Double, values, 2, speed, nullptr, nullptr, format)) return false;
  range = {values[0], values[1]};
  return true;
}

bool editSinusoidRanges(SinusoidRanges& ranges) {
  bool changed = editRange("Amplitude (deg)", ranges.amplitude_deg, 0.5f, "%.1f");
  changed |= editRange("Frequency (rad/s)", ranges.frequency_rad_per_s, 0.05f, "%.2f");
  changed |= editRange("Phase (deg)", ranges.phase_deg, 1.0f, "%.0f");
  return changed;
}

/// The optimiser combo (next Start) and, for CMA-ES, its settings; true when CMA-ES's changed.
bool editOptimiser(GaSettings& ga, bool& kind_changed) {
  gui::sectionTitle("Optimiser");
  int kind = ga.optimiser == OptimiserKind::Cmaes ? 1 : 0;
  kind_changed = ImGui::Combo("Optimiser", &kind, "Genetic algorithm (thesis)\0CMA-ES\0");
  gui::recordLastItem("Optimiser");
  if (kind_changed) ga.optimiser = kind == 1 ? OptimiserKind::Cmaes : OptimiserKind::Ga;
  gui::helpMarker("The thesis' GA, or CMA-ES with IPOP restarts (docs/genetic-algorithm.md). Next Start.");
  if (ga.optimiser != OptimiserKind::Cmaes) return false;
  bool changed = gui::editInt("Population (lambda)", ga.cmaes.population, 0, 100000);
  gui::recordLastItem("Population (lambda)");
  gui::helpMarker("Samples per generation; 0 = 4 + floor(3 ln n) for n genes. Each restart doubles it.");
  changed |= gui::editDouble("Initial step size", ga.cmaes.initial_step_size, 0.005f, 0.001, 1.0, "%.3f");
  gui::helpMarker("sigma0 in gene units (every gene spans [0,1]).");
  changed |= gui::checkbox("Restart when stalled (IPOP)", &ga.cmaes.restarts);
  if (ga.cmaes.restarts) changed |= gui::editInt("Max restarts", ga.cmaes.max_restarts, 0, kMaxCmaesRestarts);
  return changed;
}

bool editPopulation(GaSettings& ga, const Task& task) {
  gui::sectionTitle(ga.optimiser == OptimiserKind::Cmaes ? "Run length" : "Population");
  bool changed = false;
  if (ga.optimiser == OptimiserKind::Ga) {
    changed |= gui::editInt("Individuals", ga.number_of_individuals, 2, 100000);
    gui::recordLastItem("Individuals");
  }
  changed |= gui::editInt("Generations", ga.number_of_generations, 1, 1000000);
  gui::recordLastItem("Generations");
  if (ga.optimiser == OptimiserKind::Ga) {
    changed |= gui::editDouble("First generation factor", ga.first_generation_factor, 0.05f, 1.0, 100.0, "%.2f");
    gui::helpMarker("The first, random generation is this many times larger.");
  }
  bool by_error = ga.good_solution_error_percent.has_value();
  if (gui::checkbox("Stop at a final error of", &by_error)) {
    ga.good_solution_error_percent = by_error ? std::optional<double>(kDefaultGoodSolutionErrorPercent) : std::nullopt;
    changed = true;
  }
  if (ga.good_solution_error_percent) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    changed |= gui::editDouble("%##good_error", *ga.good_solution_error_percent, 0.05f, 0.0, 100.0, "%.2f");
  }
  gui::helpMarker("A good solution: the run stops once the best individual's final error is at most this percentage "
                  "of the distance the task asks for (whatever the standardising values are).");
  changed |= gui::editDouble("Good solution value", ga.good_solution_value, 0.001f, 0.0, 0.0, "%.4f");
  gui::helpMarker("The run also stops once the best fitness is at most this (the thesis' a_good_solution_value). "
                  "Fitness is scaled by the standardising values, not by the task's own distance: a position "
                  "error of 0.05 x the standardising distance gives 0.05. 0 leaves the stop to the final error.");
  changed |= gui::editInt("Genotype dimension", ga.genotype_dimension, 0, 100000);
  std::string derived = "0 derives it from the task: " + describeGenomeLength(task) + " = " +
                        std::to_string(task.genomeLength()) + " genes.";
  gui::helpMarker(derived.c_str());
  return changed;
}

bool editSelection(GaSettings& ga) {
  gui::sectionTitle("Selection and crossover");
  bool changed = false;
  int selection = ga.selection == SelectionMethod::Roulette ? 0 : 1;
  if (ImGui::Combo("Selection", &selection, "Roulette\0Category\0")) {
    ga.selection = selection == 0 ? SelectionMethod::Roulette : SelectionMethod::Category;
    changed = true;
  }
  int crossover = static_cast<int>(ga.crossover);
  if (ImGui::Combo("Crossover", &crossover, "Linear\0Blend\0Fitness-proportioned\0")) {
    ga.crossover = static_cast<CrossoverMethod>(crossover);
    changed = true;
  }
  changed |= editFraction("Selection rate", ga.selection_rate);
  gui::helpMarker("Fraction of the best individuals copied unchanged (elitism).");
  changed |= editFraction("Discard rate", ga.discard_rate);
  gui::helpMarker("Fraction of the worst individuals replaced by random ones.");
  changed |= gui::editDouble("Elite similarity threshold", ga.elite_similarity_threshold, 0.001f, 0.0, 1.0, "%.4f");
  gui::helpMarker("Category selection: elite members closer than this to a better one leave the elite.");
  return changed;
}

bool editMutation(GaSettings& ga) {
  gui::sectionTitle("Mutation");
  bool changed = false;
  bool dynamic = ga.mutation_mode == MutationMode::Dynamic;
  if (gui::checkbox("Dynamic mutation probability", &dynamic)) {
    ga.mutation_mode = dynamic ? MutationMode::Dynamic : MutationMode::Static;
    changed = true;
  }
  if (dynamic) {
    changed |= editFraction("Min probability", ga.min_mutation_probability);
    changed |= editFraction("Max probability", ga.max_mutation_probability);
    changed |= gui::editDouble("Normaliser", ga.mutation_probability_normalizer, 0.05f, 0.001, 1000.0, "%.3f");
    gui::helpMarker("RF of eq. 3.7: how fast the probability follows the population's spread.");
  } else {
    changed |= editFraction("Probability", ga.mutation_probability);
  }
  changed |= editFraction("Mutation range", ga.mutation_range);
  gui::helpMarker("A mutated gene moves by up to this much of its range.");
  return changed;
}

bool editRun(GaSettings& ga) {
  gui::sectionTitle("Run");
  bool changed = false;
  std::uint64_t step = 1;
  changed |= ImGui::InputScalar("Seed", ImGuiDataType_U64, &ga.seed, &step);
  gui::helpMarker("One seed reproduces a run bit for bit, whatever the thread count (next Start).");
  changed |= gui::editInt("Threads", ga.threads, 0, 256);
  gui::helpMarker("0 uses every core (next Start). The workers run at a lower priority than the editor.");
  return changed;
}

bool editGeneRanges(Project& project) {
  gui::sectionTitle("Gene ranges (next Start)");
  GaSettings& ga = project.evolution.ga;
  bool changed = false;
  if (ImGui::TreeNodeEx("Every joint", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= editSinusoidRanges(ga.gene_ranges);
    ImGui::TreePop();
  }
  for (const std::string& joint : project.task.controlled_joints) {
    ImGui::PushID(joint.c_str());
    auto found = ga.joint_gene_ranges.find(joint);
    bool own = found != ga.joint_gene_ranges.end();
    std::string label = joint + ": own ranges";
    if (gui::checkbox(label.c_str(), &own)) {
      if (own) ga.joint_gene_ranges[joint] = ga.gene_ranges;
      else ga.joint_gene_ranges.erase(joint);
      changed = true;
    }
    if (own) {
      ImGui::Indent();
      changed |= editSinusoidRanges(ga.joint_gene_ranges[joint]);
      ImGui::Unindent();
    }
    ImGui::PopID();
  }
  return changed;
}

}  // namespace

void drawEvolutionSettingsTab(EditorState& state, EvolutionWorkspace& workspace) {
  GaSettings& ga = state.project.evolution.ga;
  ImGui::PushItemWidth(-190.0f);
  bool kind_changed = false;
  bool ga_changed = editOptimiser(ga, kind_changed);
  ga_changed |= editPopulation(ga, state.project.task);
  if (ga.optimiser == OptimiserKind::Ga) {
    ga_changed |= editSelection(ga);
    ga_changed |= editMutation(ga);
  }
  bool changed = ga_changed || kind_changed;
  changed |= editRun(ga);
  changed |= editGeneRanges(state.project);
  ImGui::PopItemWidth();
  if (changed) state.noteEdit("Change evolution settings");

  Diagnostics problems = validateGaSettings(ga);
  for (const Diagnostic& problem : problems.items())
    ImGui::TextColored(kErrorColour, "%s: %s", problem.where.element.c_str(), problem.message.c_str());
  // Valid GA changes go to a running evolution at once (it applies them between generations).
  if (ga_changed && !problems.hasErrors()) workspace.updateSettings(ga);
}

}  // namespace gac::editor
