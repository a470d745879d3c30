#include "editor/evolution/evolution_hooks.hpp"

#include <algorithm>

#include "core/evolution/run_ending.hpp"
#include "core/model/enum_names.hpp"
#include "editor/app/json_writer.hpp"
#include "editor/evolution/evolution_workspace.hpp"
#include "editor/evolution/runs_folder.hpp"
#include "editor/evolution/run_actions.hpp"

namespace gac::editor {

namespace {

const char* stateName(const EvolutionWorkspace& workspace) {
  if (!workspace.hasRun()) return "not_started";
  switch (workspace.status().state) {
    case evolution::RunnerState::NotStarted: return "not_started";
    case evolution::RunnerState::Running: return "running";
    case evolution::RunnerState::Paused: return "paused";
    case evolution::RunnerState::Finished: return "finished";
    case evolution::RunnerState::Failed: return "failed";
  }
  return "";
}

const char* endReasonName(evolution::RunEndReason reason) {
  switch (reason) {
    case evolution::RunEndReason::GenerationLimit: return "generation_limit";
    case evolution::RunEndReason::GoodError: return "good_error";
    case evolution::RunEndReason::GoodFitness: return "good_fitness";
    case evolution::RunEndReason::Converged: return "converged";
    case evolution::RunEndReason::Stopped: return "stopped";
  }
  return "";
}

const char* shownName(ShownIndividual shown) {
  switch (shown) {
    case ShownIndividual::Best: return "best";
    case ShownIndividual::PopulationRow: return "population_row";
    case ShownIndividual::Tweaked: return "tweaked";
    case ShownIndividual::Loaded: return "loaded";
  }
  return "";
}

void writeNumbers(JsonWriter& json, const char* key, const std::vector<double>& numbers) {
  json.beginArray(key);
  for (double number : numbers) json.value(nullptr, number);
  json.endArray();
}

}  // namespace

EvolutionWorkspace& evolutionWorkspace(EditorState& state) {
  if (!state.evolution_workspace) state.evolution_workspace = std::make_shared<EvolutionWorkspace>();
  return *state.evolution_workspace;
}

void updateEvolution(EditorState& state, double real_seconds) {
  if (state.evolution.document_serial != state.document_serial) {
    state.evolution.document_serial = state.document_serial;
    loadRunsFolder(state);
    if (state.evolution_workspace || !state.project.evolution.animation_genome.empty()) playKeptAnimation(state);
  }
  if (!state.evolution_workspace) return;
  EvolutionWorkspace& workspace = *state.evolution_workspace;
  workspace.update(real_seconds);
  const bool was_running = state.evolution.running;
  state.evolution.running = workspace.running();
  state.evolution.paused = workspace.paused();
  // The status bar's "Evolution started" must not outlive the run.
  if (was_running && !state.evolution.running) {
    const evolution::RunnerStatus& status = workspace.status();
    if (status.ending) state.setStatus("Evolution ended: " + evolution::describeRunEnding(*status.ending));
    else if (status.state == evolution::RunnerState::Failed) state.setStatus("Evolution failed: " + status.error);
  }
  // While the animation plays, the timeline's cursor follows it; moving the cursor scrubs it.
  PlaybackClock& clock = workspace.playback();
  if (state.show_evolution && !state.active_pose.active() && workspace.shownTrajectory()) {
    if (state.evolution.timeline_synced >= 0.0 && state.timeline_time != state.evolution.timeline_synced) {
      clock.time = std::clamp(state.timeline_time, 0.0, workspace.playbackDuration());
      clock.playing = false;  // as the Time slider: scrubbing holds the frame
    }
    state.timeline_time = state.evolution.timeline_synced = clock.time;
  } else {
    state.evolution.timeline_synced = -1.0;
  }
  state.evolution.animation_playing = evolutionFrameNeeds(state).animation_rate_hz > 0.0;
  if (const auto* snapshot = workspace.snapshot()) {
    state.evolution.generation = snapshot->stats.generation;
    state.evolution.best_fitness = snapshot->stats.best;
  } else {
    state.evolution.generation = 0;
    state.evolution.best_fitness.reset();
  }
}

EvolutionFrameNeeds evolutionFrameNeeds(const EditorState& state) {
  const auto& workspace = state.evolution_workspace;
  if (!workspace || !state.show_evolution) return {};
  EvolutionFrameNeeds needs;
  needs.working = workspace->running() || workspace->previewPending();
  const PlaybackClock& clock = workspace->playback();
  if (clock.playing && workspace->playbackDuration() > 0.0 && !state.active_pose.active())
    needs.animation_rate_hz = workspace->shownTrajectory()->rate * clock.speed;
  return needs;
}

std::vector<BodyPlacement> evolutionPlacements(const EditorState& state) {
  const auto& workspace = state.evolution_workspace;
  if (!workspace || !state.show_evolution || state.active_pose.active() || !workspace->shownTrajectory()) return {};
  return sampleTrajectory(*workspace->shownTrajectory(), state.project.structure, workspace->playback().time);
}

void writeEvolutionDump(JsonWriter& json, const EditorState& state) {
  writeNumbers(json, "animation_genome", state.project.evolution.animation_genome);
  json.value("runs_folder", runsFolder(state));
  if (!state.evolution_workspace) {
    json.value("evolution_state", "not_started");
    return;
  }
  const EvolutionWorkspace& workspace = *state.evolution_workspace;
  json.value("evolution_state", stateName(workspace));
  json.value("run_directory", workspace.runDirectory().string());
  json.value("run_file_errors", workspace.status().file_errors);
  json.value("evolution_error", workspace.hasRun() ? workspace.status().error : workspace.startError());
  json.value("evolution_command_errors", workspace.status().command_errors);
  if (const auto& end = workspace.status().ending) {
    json.value("end_reason", endReasonName(end->reason));
    json.value("end_text", evolution::describeRunEnding(*end));
  } else {
    json.null("end_reason");
  }
  if (const auto* snapshot = workspace.snapshot()) {
    json.value("mean_fitness", snapshot->stats.mean);
    if (snapshot->best_error_percent) json.value("best_error_percent", *snapshot->best_error_percent);
    else json.null("best_error_percent");
    json.value("evaluations", static_cast<std::size_t>(snapshot->stats.evaluations));
    json.value("population_size", snapshot->population.size());
    json.value("settings_population", snapshot->settings.number_of_individuals);
    json.value("mutation_probability", snapshot->stats.mutation_probability);
    json.value("optimiser", std::string(toString(snapshot->settings.optimiser)));
    json.value("sigma", snapshot->stats.sigma);
    writeNumbers(json, "best_genome", snapshot->best_genome);
    if (snapshot->history) writeNumbers(json, "best_fitness_history", snapshot->history->best_fitness);
    std::vector<double> fitness;
    bool contains_shown = false;
    for (const evolution::PopulationRow& row : snapshot->population) {
      fitness.push_back(row.fitness);
      contains_shown = contains_shown || row.genome == workspace.shownGenome();
    }
    writeNumbers(json, "population_fitness", fitness);
    // Whether the runner's population holds the genome the viewport shows (e.g. once injected).
    json.value("population_contains_shown", contains_shown);
    // The genes the runner holds (what it acknowledged, not what the UI asked for).
    json.beginArray("locked_genes");
    for (const ga::LockedGene& gene : snapshot->locked_genes) {
      json.beginObject();
      json.value("index", gene.index);
      json.value("value", gene.value);
      json.endObject();
    }
    json.endArray();
  }
  json.value("injected_count", workspace.injectedCount());
  json.value("shown_individual", shownName(workspace.shown()));
  json.value("shown_row", workspace.shownRow());
  writeNumbers(json, "shown_genome", workspace.shownGenome());
  if (workspace.shownResult()) json.value("shown_fitness", workspace.shownResult()->fitness);
  else json.null("shown_fitness");
  json.value("animation_switches", workspace.animationSwitches());
  json.value("playback_time", workspace.playback().time);
  json.value("timeline_time", state.timeline_time);
  json.value("playback_duration", workspace.playbackDuration());
  std::vector<BodyPlacement> placements = evolutionPlacements(state);
  json.beginArray("shown_bodies");
  for (std::size_t i = 0; i < placements.size(); ++i) {
    json.beginObject();
    json.value("name", state.project.structure.bodies[i].name);
    json.value("position", placements[i].position);
    // Where the viewport draws it (window pixels), to check overlays against.
    double x = 0, y = 0;
    if (state.camera.project(state.viewport_rect, placements[i].position, x, y)) json.value("screen", Vec3{x, y, 0.0});
    else json.null("screen");
    json.endObject();
  }
  json.endArray();
}

}  // namespace gac::editor
