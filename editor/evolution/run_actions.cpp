#include "editor/evolution/run_actions.hpp"

#include <filesystem>

#include "core/evolution/run_directory.hpp"
#include "core/evolution/run_session.hpp"
#include "core/io/project_files.hpp"
#include "core/io/run_files.hpp"
#include "editor/evolution/evolution_hooks.hpp"
#include "editor/evolution/evolution_workspace.hpp"
#include "editor/evolution/runs_folder.hpp"
#include "editor/validation_view.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

/// The document as a run stores it: its environment file absolute, and no element citing
/// the file line it was once read from (problems then name the element as edited).
Project projectToRun(const EditorState& state) {
  Project project = withoutSources(state.project);
  evolution::makeEnvironmentFileAbsolute(project, documentFolder(state));
  return project;
}

void afterStart(EditorState& state, EvolutionWorkspace& workspace, const std::string& what, const std::string& done) {
  state.evolution.running = workspace.running();
  if (!workspace.running()) {
    state.setStatus("Cannot " + what + ": " + workspace.startError());
    return;
  }
  state.show_evolution = true;
  // The viewport plays the evolving animation: leave pose editing, which shows the start pose.
  state.active_pose = {};
  state.active_pose_body.clear();
  state.setStatus(done + ": writing " + workspace.runDirectory().string());
}

}  // namespace

void startEvolutionAction(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  state.commitPendingEdit(false);
  // The document as it is in the editor, saved or not: its problems by what they are about.
  if (state.diagnostics.hasErrors()) {
    const std::size_t errors = state.diagnostics.errorCount();
    workspace.refuseStart("the document has " + std::to_string(errors) + (errors == 1 ? " problem: " : " problems: ") +
                          describeErrors(state.diagnostics) +
                          " (the inspector lists them: Evolution in the toolbar switches back to it)");
    afterStart(state, workspace, "start the evolution", "");
    return;
  }
  workspace.start(projectToRun(state), {newRunDirectory(state), false});
  afterStart(state, workspace, "start the evolution", "Evolution started");
}

bool canContinueRun(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  return workspace.canStart() && !workspace.runDirectory().empty() &&
         fs::exists(evolution::RunDirectory{workspace.runDirectory()}.generationFile());
}

void continueRunAction(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  if (!canContinueRun(state)) return;
  workspace.start(state.project, {workspace.runDirectory(), true});
  afterStart(state, workspace, "continue the run", "Run continued");
}

void keepShownAnimationAction(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  const std::vector<double>& genome = workspace.shownGenome();
  if (genome.empty()) {
    state.setStatus("No animation is shown to keep");
    return;
  }
  if (genome.size() != state.project.task.genomeLength()) {
    state.setStatus("The shown animation has " + std::to_string(genome.size()) + " genes; the document's task needs " +
                    std::to_string(state.project.task.genomeLength()) + " (the task changed since it was evolved)");
    return;
  }
  state.project.evolution.animation_genome = genome;
  state.noteEdit("Keep the shown animation");
  state.setStatus("The shown animation is kept in the document (saved with it)");
}

bool openRunAction(EditorState& state, const std::string& path) {
  const evolution::RunDirectory run{path};
  auto project = io::loadProject(run.project());
  auto genome = io::readGenomeFile(run.bestGenome());
  if (!project || !genome) {
    state.error_message = path + " is not a run directory that can be opened:\n" + project.diagnostics().toString() +
                          genome.diagnostics().toString();
    return false;
  }
  // The run's genome only means this animation for the character and task it was evolved on.
  if (!(project->structure == state.project.structure) || !(project->task == state.project.task)) {
    state.error_message = path + " was evolved from another character or task than the open document.\nOpen " +
                          run.project().string() + " to see it.";
    return false;
  }
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  if (!workspace.playGenome(project.value(), std::move(genome).value(), "the best of " + path, path)) {
    state.error_message = "Cannot play " + run.bestGenome().string() + ":\n" + workspace.startError();
    return false;
  }
  state.show_evolution = true;
  state.active_pose = {};
  state.setStatus("Playing the best of " + path + " (Continue run resumes it)");
  return true;
}

void playKeptAnimation(EditorState& state) {
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  if (!workspace.reset()) return;  // a run is going: it keeps the viewport
  const std::vector<double>& genome = state.project.evolution.animation_genome;
  if (genome.empty() || genome.size() != state.project.task.genomeLength()) return;
  if (workspace.playGenome(projectToRun(state), genome, "the kept animation")) state.show_evolution = true;
}

}  // namespace gac::editor
