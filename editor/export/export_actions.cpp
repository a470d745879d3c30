#include "editor/export/export_actions.hpp"

#include <filesystem>

#include "editor/evolution/evolution_hooks.hpp"
#include "editor/evolution/evolution_workspace.hpp"
#include "editor/export/animation_export_job.hpp"
#include "editor/export/export_folder.hpp"
#include "editor/files/document_files.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

constexpr int kScriptedFramesPerStep = 8;
constexpr double kFrameBudgetSeconds = 0.025;

void reportFinished(EditorState& state, const AnimationExportJob& job) {
  if (job.failed()) state.error_message = job.message();
  else state.setStatus(job.message());
}

}  // namespace

void openExportDialog(EditorState& state) {
  openFileDialog(state, FileDialogState::Purpose::ExportAnimation);
  FileDialogState& dialog = state.file_dialog;
  std::error_code error;
  if (!state.export_folder.empty() && fs::is_directory(state.export_folder, error)) dialog.directory = state.export_folder;
  const auto& choices = animationExportChoices();
  const std::size_t choice = static_cast<std::size_t>(dialog.export_choice) < choices.size()
                                 ? static_cast<std::size_t>(dialog.export_choice) : 0;
  const bool plot = choices[choice] == exports::ExportFormat::Plot;
  dialog.file_name = withExportExtension(plot ? "fitness" : "animation", choices[choice]);
}

bool exportAnimationAction(EditorState& state, const std::string& path) {
  if (state.export_job) {
    state.error_message = "An export is still running: wait for it or cancel it first.";
    return false;
  }
  EvolutionWorkspace& workspace = evolutionWorkspace(state);
  const auto& choices = animationExportChoices();
  const auto index = static_cast<std::size_t>(state.file_dialog.export_choice);
  AnimationExportRequest request;
  request.path = path;
  request.format = animationExportFormatFor(path, index < choices.size() ? choices[index] : std::nullopt);
  request.project = state.project;
  request.trajectory = workspace.shownTrajectory();
  request.run_directory = workspace.runDirectory();
  std::shared_ptr<AnimationExportJob> job = AnimationExportJob::start(std::move(request));
  rememberExportFolder(state, path);
  if (!job->finished()) {
    state.export_job = std::move(job);  // a video: stepAnimationExport goes on with it
    return true;
  }
  reportFinished(state, *job);
  return !job->failed();
}

void stepAnimationExport(EditorState& state) {
  if (!state.export_job) return;
  AnimationExportJob& job = *state.export_job;
  job.step(state.scripted ? kScriptedFramesPerStep : 1 << 20, state.scripted ? 1e9 : kFrameBudgetSeconds);
  if (!job.finished()) return;
  reportFinished(state, job);
  state.export_job.reset();
}

void cancelAnimationExport(EditorState& state) {
  if (!state.export_job) return;
  state.export_job->cancel();
  reportFinished(state, *state.export_job);
  state.export_job.reset();
}

}  // namespace gac::editor
