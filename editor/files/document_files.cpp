#include "editor/files/document_files.hpp"

#include <algorithm>
#include <filesystem>

#include "core/io/project_files.hpp"
#include "editor/evolution/runs_folder.hpp"
#include "editor/files/autosave.hpp"
#include "editor/files/recent_files.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

/// The absolute, "."- and ".."-free spelling of `path`, so that one file has one entry
/// in the recent files and one recovery file however it was named.
std::string absolutePath(const fs::path& path) {
  std::error_code error;
  fs::path normal = fs::absolute(path, error).lexically_normal();
  if (normal.filename().empty() && normal.has_parent_path()) normal = normal.parent_path();  // "walker/"
  return normal.string();
}

std::string withProjectSuffix(std::string path) {
  if (!io::isProjectJsonPath(path)) path += std::string(io::kProjectFileSuffix);
  return path;
}

}  // namespace

Project newProject() {
  Project project;
  project.name = "Untitled";
  project.view.orbit_target = {0.0, 0.5, 0.0};
  project.view.orbit_distance = 8.0;
  // A good solution is judged on the final error, whatever the user drags: the fitness scale
  // (the standardising distance) has nothing to do with the distance the task asks for.
  project.evolution.ga.good_solution_error_percent = kDefaultGoodSolutionErrorPercent;
  project.evolution.ga.good_solution_value = 0.0;
  return project;
}

void newDocument(EditorState& state) {
  state.replaceDocument(newProject(), "");
  state.setStatus("New document");
}

bool openDocument(EditorState& state, const std::string& path) {
  Result<Project> loaded = io::loadProject(path);
  if (!loaded) {
    state.error_message = "Cannot open " + path + ":\n" + loaded.diagnostics().toString();
    return false;
  }
  std::error_code error;
  bool is_folder = fs::is_directory(path, error);
  // A thesis folder becomes an untitled document (Save asks where the JSON goes); a
  // folder with one project file opens that file.
  std::string document_path;
  if (!is_folder) document_path = absolutePath(path);
  else
    for (const auto& entry : fs::directory_iterator(path, error))
      if (io::isProjectJsonPath(entry.path())) document_path = absolutePath(entry.path());
  Project project = std::move(loaded).value();
  if (project.name.empty()) project.name = fs::path(absolutePath(path)).filename().string();
  state.replaceDocument(std::move(project), document_path);
  rememberRecentFile(state, document_path.empty() ? absolutePath(path) : document_path);
  std::string summary = std::to_string(state.project.structure.bodies.size()) + " bodies, " +
                        std::to_string(state.project.structure.hinges.size()) + " hinges";
  state.setStatus("Opened " + path + " (" + summary + ")");
  offerRecoveryIfNewer(state);
  return true;
}

bool saveDocument(EditorState& state, const std::string& requested_path) {
  std::string path = withProjectSuffix(requested_path);
  state.project.view = state.camera.toView();
  if (state.project.name.empty() || state.project.name == "Untitled") {
    std::string stem = fs::path(path).filename().string();
    state.project.name = stem.substr(0, stem.size() - io::kProjectFileSuffix.size());
  }
  Diagnostics problems = io::saveProjectJson(state.project, path);
  if (problems.hasErrors()) {
    state.error_message = "Cannot save " + path + ":\n" + problems.toString();
    return false;
  }
  removeRecoveryFile(state);  // the one of the old name (or of the untitled document)
  const std::string old_path = state.document_path;
  state.markSaved(absolutePath(path));
  removeRecoveryFile(state);
  if (state.document_path != old_path) rememberRunsFolder(state);
  rememberRecentFile(state, state.document_path);
  state.setStatus("Saved " + path);
  return true;
}

void requestDocumentAction(EditorState& state, PendingDocumentAction action) {
  if (state.dirty()) {
    state.pending_action = std::move(action);
    state.unsaved_prompt_requested = true;
    return;
  }
  performDocumentAction(state, action);
}

void performDocumentAction(EditorState& state, const PendingDocumentAction& action) {
  // Closing a document normally: its changes were saved or discarded, so no recovery.
  if (action.kind != PendingDocumentAction::Kind::None) removeRecoveryFile(state);
  switch (action.kind) {
    case PendingDocumentAction::Kind::Quit: state.quit_confirmed = true; break;
    case PendingDocumentAction::Kind::New: newDocument(state); break;
    case PendingDocumentAction::Kind::Open: openDocument(state, action.path); break;
    case PendingDocumentAction::Kind::None: break;
  }
}

void openDroppedPaths(EditorState& state, const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  requestDocumentAction(state, {PendingDocumentAction::Kind::Open, paths.front()});
  if (paths.size() > 1 && state.error_message.empty())
    state.setStatus("Dropped " + std::to_string(paths.size()) + " items: one document opens at a time, took " + paths.front());
}

void saveOrAskForPath(EditorState& state) {
  if (state.document_path.empty()) openFileDialog(state, FileDialogState::Purpose::SaveAs);
  else saveDocument(state, state.document_path);
}

void openFileDialog(EditorState& state, FileDialogState::Purpose purpose) {
  std::error_code error;
  FileDialogState& dialog = state.file_dialog;
  dialog.purpose = purpose;
  dialog.requested = true;
  dialog.directory = state.document_path.empty() ? fs::current_path(error).string()
                                                 : fs::path(state.document_path).parent_path().string();
  dialog.file_name = purpose == FileDialogState::Purpose::SaveAs
                         ? (state.document_path.empty() ? state.project.name + std::string(io::kProjectFileSuffix)
                                                        : fs::path(state.document_path).filename().string())
                         : "";
}

std::string windowTitle(const EditorState& state) {
  std::string name = state.document_path.empty() ? state.project.name : fs::path(state.document_path).filename().string();
  if (name.empty()) name = "Untitled";
  return name + (state.dirty() ? "*" : "") + " - GAC Editor";
}

}  // namespace gac::editor
