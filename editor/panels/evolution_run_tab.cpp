// The Evolution panel's Run tab: the run's buttons and live numbers, what the viewport
// plays (with its scrubber and speed), and the progress plots.

#include <imgui.h>
#include <imgui_internal.h>  // GetActiveID: the Runs folder field is being typed in
#include <imgui_stdlib.h>

#include <cmath>
#include <string>

#include "core/evolution/run_ending.hpp"
#include "editor/app/frame_pacing.hpp"
#include "editor/evolution/evolution_hooks.hpp"
#include "editor/evolution/run_actions.hpp"
#include "editor/evolution/runs_folder.hpp"
#include "editor/export/export_actions.hpp"
#include "editor/files/document_files.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/evolution_tabs.hpp"

namespace gac::editor {

namespace {

const ImVec4 kErrorColour(0.95f, 0.45f, 0.40f, 1.0f);

/// "1 h 02 min", "3 min 05 s" or "12 s".
std::string formatDuration(double seconds) {
  long total = std::lround(seconds);
  char text[32];
  if (total >= 3600) std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, total / 60 % 60);
  else if (total >= 60) std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
  else std::snprintf(text, sizeof text, "%ld s", total);
  return text;
}

const char* stateText(const EvolutionWorkspace& workspace) {
  if (!workspace.hasRun()) return "Not started";
  const evolution::RunnerStatus& status = workspace.status();
  switch (status.state) {
    case evolution::RunnerState::NotStarted: return "Starting";
    case evolution::RunnerState::Running: return status.stop_requested ? "Stopping after this generation" : "Running";
    case evolution::RunnerState::Paused: return "Paused";
    case evolution::RunnerState::Finished: return "Finished";
    case evolution::RunnerState::Failed: return "Failed";
  }
  return "";
}

/// A button that is drawn greyed out (and does nothing) unless `enabled`.
bool buttonIf(const char* label, bool enabled) {
  ImGui::BeginDisabled(!enabled);
  bool pressed = gui::button(label);
  ImGui::EndDisabled();
  return pressed && enabled;
}

void drawRunButtons(EditorState& state, EvolutionWorkspace& workspace) {
  const evolution::RunnerStatus& status = workspace.status();
  bool active = workspace.running() && !status.stop_requested;
  if (buttonIf("Start evolution", workspace.canStart())) startEvolutionAction(state);
  if (!workspace.canStart() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("An evolution is running: Stop it to start another");
  ImGui::SameLine();
  bool pause_pending = active && !workspace.paused();
  if (buttonIf("Pause", pause_pending)) workspace.pause();
  ImGui::SameLine();
  if (buttonIf("Resume", active)) workspace.resume();
  ImGui::SameLine();
  if (buttonIf("Stop", active)) workspace.stop();
  ImGui::SameLine();
  if (buttonIf("Continue run", canContinueRun(state))) continueRunAction(state);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Resume the run directory below from its generation file (like gac evolve --resume)");
}

/// The one place runs go (runs_folder.hpp), shown before the first Start, and which of its
/// run directories this run writes.
void drawRunsFolder(EditorState& state, EvolutionWorkspace& workspace) {
  const std::string folder = runsFolder(state);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Runs folder");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const bool editing = ImGui::GetActiveID() == ImGui::GetID("##runs_folder");
  if (!editing) state.runs_folder_field = folder;
  ImGui::InputText("##runs_folder", &state.runs_folder_field);
  gui::recordLastItem("Runs folder");
  if (ImGui::IsItemDeactivatedAfterEdit()) chooseRunsFolder(state, state.runs_folder_field);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nEach Start writes a new run directory (gac evolve's) in this folder.\n%s\nEmpty: back to %s",
                      folder.c_str(),
                      state.runs_folder.empty() ? "The default, beside the document." : "Your choice, remembered for this document.",
                      defaultRunsFolder(state).c_str());
  // One short line whatever the state (the widgets below never move under the mouse), ending
  // in the folder's own name: the field may be too narrow to show the end of the path.
  const std::filesystem::path& current = workspace.runDirectory();
  const std::string folder_name = std::filesystem::path(folder).filename().string();
  if (current.empty()) {
    ImGui::TextDisabled("Next run: %s/<date>-<time>-seed%s", folder_name.c_str(),
                        std::to_string(state.project.evolution.ga.seed).c_str());
  } else {
    const bool inside = current.parent_path() == std::filesystem::path(folder);
    ImGui::TextDisabled("This run: %s", inside ? (folder_name + "/" + current.filename().string()).c_str() : current.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", current.c_str());
  }
  if (!workspace.status().file_errors.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", workspace.status().file_errors.c_str());
    ImGui::PopTextWrapPos();
  }
}

/// Keeping, exporting and opening animations.
void drawResultButtons(EditorState& state, EvolutionWorkspace& workspace) {
  if (buttonIf("Use shown individual", !workspace.shownGenome().empty())) keepShownAnimationAction(state);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Keep the shown animation in the document: saved with it and played when it is opened");
  ImGui::SameLine();
  if (buttonIf("Export animation...", workspace.shownTrajectory() != nullptr)) openExportDialog(state);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Write the shown animation as a trajectory, CSV, glTF, GLB, BVH, MP4, GIF or filmstrip, or the run's plot");
  ImGui::SameLine();
  if (buttonIf("Open run...", workspace.canStart())) openFileDialog(state, FileDialogState::Purpose::OpenRun);
  const auto& kept = state.project.evolution.animation_genome;
  if (kept.empty()) ImGui::TextDisabled("The document keeps no animation");
  else if (kept == workspace.shownGenome()) ImGui::TextDisabled("The document keeps this animation");
  else ImGui::TextDisabled("The document keeps another animation (%zu genes)", kept.size());
}

void drawLiveNumbers(const EvolutionWorkspace& workspace) {
  ImGui::Text("%s", stateText(workspace));
  if (!workspace.startError().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", workspace.startError().c_str());
    ImGui::PopTextWrapPos();
  }
  if (const auto& end = workspace.status().ending) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::Text("Ended: %s", evolution::describeRunEnding(*end).c_str());
    gui::recordLastItem("Run ended");
    ImGui::PopTextWrapPos();
  }
  if (!workspace.status().error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", workspace.status().error.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!workspace.status().command_errors.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "Rejected: %s", workspace.status().command_errors.c_str());
    ImGui::PopTextWrapPos();
  }
  const auto* snapshot = workspace.snapshot();
  if (!snapshot) {
    if (workspace.running()) ImGui::TextDisabled("Evaluating the first generation...");
    return;
  }
  const ga::GenerationStats& stats = snapshot->stats;
  const EvolutionRates& rates = workspace.rates();
  if (ImGui::BeginTable("LiveNumbers", 4, ImGuiTableFlags_SizingStretchProp)) {
    auto cell = [](const char* name, const std::string& value) {
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", name);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(value.c_str());
    };
    char text[64];
    std::snprintf(text, sizeof text, "%d / %d", stats.generation, snapshot->settings.number_of_generations);
    cell("Generation", text);
    std::snprintf(text, sizeof text, "%.1f", rates.evaluations_per_second);
    cell("Evaluations/s", text);
    if (snapshot->best_error_percent)
      std::snprintf(text, sizeof text, "%.5g (error %.3g %%)", stats.best, *snapshot->best_error_percent);
    else
      std::snprintf(text, sizeof text, "%.5g", stats.best);
    cell("Best", text);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The best fitness so far: lower is better (0 would reach every goal exactly).\n"
                        "The error is the best's final distance from its goals, in percent of the distance the task asks for.");
    std::snprintf(text, sizeof text, "%.5g", stats.mean);
    cell("Mean", text);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The mean fitness of this generation (lower is better)");
    cell("ETA", workspace.paused()                             ? std::string("paused")
                : workspace.running() && rates.eta_seconds ? formatDuration(*rates.eta_seconds)
                                                           : std::string("-"));
    if (snapshot->settings.optimiser == OptimiserKind::Cmaes) {
      std::snprintf(text, sizeof text, "%.4g (restart %d)", stats.sigma, stats.restart);
      cell("Sigma", text);
    } else {
      std::snprintf(text, sizeof text, "%.3f", stats.mutation_probability);
      cell("Mutation p", text);
    }
    ImGui::EndTable();
  }
}

/// The trade-off between a smooth view and the run's evaluations/s (frame_pacing.hpp).
void drawFrameRateChoice(EditorState& state) {
  auto name = [](int rate) { return rate > 0 ? std::to_string(rate) + " frames/s" : std::string("no limit"); };
  ImGui::SetNextItemWidth(-190.0f);
  if (ImGui::BeginCombo("Frame rate while evolving", name(state.evolving_frame_rate).c_str())) {
    for (int rate : kEvolvingFrameRates)
      if (ImGui::Selectable(name(rate).c_str(), rate == state.evolving_frame_rate)) state.evolving_frame_rate = rate;
    ImGui::EndCombo();
  }
  gui::recordLastItem("Frame rate while evolving");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Software OpenGL draws on the cores the evolution uses: fewer frames leave it more evaluations/s.\n"
                      "A still view draws no frames; an animation is drawn at most at its own rate.");
}

void drawPlayback(EditorState& state, EvolutionWorkspace& workspace) {
  gui::sectionTitle("Playback");
  std::string what = shownIndividualName(workspace);
  if (workspace.shown() == ShownIndividual::Best) what += " (follows new bests)";
  if (!workspace.shownTrajectory() && !workspace.previewPending())
    what = workspace.hasRun() ? "nothing until the first generation" : "nothing yet";
  // One line whatever the state, so that the widgets below never move under the mouse.
  if (state.active_pose.active()) {
    // Editing a pose shows the document's pose; the animation waits where it was.
    ImGui::Text("Editing the %s: the animation waits", state.active_pose.kind == PoseRef::Kind::Final ? "final pose" : "key-pose");
    ImGui::SameLine();
    if (gui::button("Watch the animation")) state.active_pose = {};
  } else {
    ImGui::Text("Playing %s", what.c_str());
  }
  if (workspace.previewPending()) {
    ImGui::SameLine();
    ImGui::TextDisabled("simulating...");
  } else if (workspace.shownResult()) {
    ImGui::SameLine();
    ImGui::TextDisabled("fitness %.5g", workspace.shownResult()->fitness);
  }
  PlaybackClock& clock = workspace.playback();
  gui::checkbox("Play", &clock.playing);
  ImGui::SameLine();
  if (gui::button("Show best")) workspace.showBest();
  float duration = static_cast<float>(workspace.playbackDuration());
  float time = static_cast<float>(clock.time);
  ImGui::SetNextItemWidth(-70.0f);
  if (ImGui::SliderFloat("Time", &time, 0.0f, std::max(duration, 0.001f), "%.2f s")) {
    clock.time = time;
    clock.playing = false;  // scrubbing holds the frame
  }
  gui::recordLastItem("Time");
  float speed = static_cast<float>(clock.speed);
  ImGui::SetNextItemWidth(-70.0f);
  if (ImGui::SliderFloat("Speed", &speed, 0.1f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) clock.speed = speed;
  gui::recordLastItem("Speed");
  drawFrameRateChoice(state);
  drawResultButtons(state, workspace);
}

}  // namespace

void drawEvolutionRunTab(EditorState& state, EvolutionWorkspace& workspace) {
  drawRunButtons(state, workspace);
  drawRunsFolder(state, workspace);
  drawLiveNumbers(workspace);
  drawPlayback(state, workspace);
  drawEvolutionPlots(workspace);
}

}  // namespace gac::editor
