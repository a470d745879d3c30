#include "editor/files/document_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/io/project_files.hpp"
#include "core/io/atomic_write.hpp"

namespace gac::editor {

namespace {

constexpr std::size_t kMaxRecentFiles = 10;
namespace fs = std::filesystem;

std::string recentFilesPath(const EditorState& state) {
  if (state.user_paths.config_dir.empty()) return {};
  return (fs::path(state.user_paths.config_dir) / "recent-files.txt").string();
}

void storeRecentFiles(const EditorState& state) {
  std::string path = recentFilesPath(state);
  if (path.empty()) return;
  std::error_code ignored;
  fs::create_directories(state.user_paths.config_dir, ignored);
  std::string content;
  for (const std::string& file : state.recent_files) content += file + "\n";
  io::writeFileAtomically(path, content);  // losing the history is not worth a dialog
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
  if (!is_folder) document_path = fs::absolute(path, error).string();
  else
    for (const auto& entry : fs::directory_iterator(path, error))
      if (io::isProjectJsonPath(entry.path()) && entry.path().string().find(".autosave.") == std::string::npos)
        document_path = fs::absolute(entry.path(), error).string();
  Project project = std::move(loaded).value();
  if (project.name.empty()) project.name = fs::path(path).filename().string();
  state.replaceDocument(std::move(project), document_path);
  rememberRecentFile(state, document_path.empty() ? fs::absolute(path, error).string() : document_path);
  std::string summary = std::to_string(state.project.structure.bodies.size()) + " bodies, " +
                        std::to_string(state.project.structure.hinges.size()) + " hinges";
  state.setStatus("Opened " + path + " (" + summary + ")");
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
  std::error_code error;
  std::string autosave = autosavePath(state);
  state.markSaved(fs::absolute(path, error).string());
  if (!autosave.empty()) fs::remove(autosave, error);
  rememberRecentFile(state, state.document_path);
  state.setStatus("Saved " + path);
  return true;
}

std::string autosavePath(const EditorState& state) {
  if (!state.document_path.empty()) {
    std::string path = state.document_path;
    if (io::isProjectJsonPath(path)) path.resize(path.size() - io::kProjectFileSuffix.size());
    return path + ".autosave" + std::string(io::kProjectFileSuffix);
  }
  if (state.user_paths.config_dir.empty()) return {};
  return (fs::path(state.user_paths.config_dir) / ("untitled.autosave" + std::string(io::kProjectFileSuffix))).string();
}

void autosaveIfDue(EditorState& state) {
  if (!state.dirty() || state.time_seconds - state.last_autosave_time < state.autosave_interval) return;
  state.last_autosave_time = state.time_seconds;
  std::string path = autosavePath(state);
  if (path.empty()) return;
  Project snapshot = state.project;
  snapshot.view = state.camera.toView();
  Diagnostics problems = io::saveProjectJson(snapshot, path);
  state.setStatus(problems.hasErrors() ? "Autosave failed: " + problems.toString() : "Autosaved to " + path);
}

void rememberRecentFile(EditorState& state, const std::string& path) {
  if (path.empty()) return;
  auto& recent = state.recent_files;
  std::erase(recent, path);
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
  storeRecentFiles(state);
}

void loadRecentFiles(EditorState& state) {
  std::string path = recentFilesPath(state);
  if (path.empty()) return;
  std::ifstream in(path);
  std::string line;
  state.recent_files.clear();
  while (std::getline(in, line) && state.recent_files.size() < kMaxRecentFiles)
    if (!line.empty()) state.recent_files.push_back(line);
}

void requestDocumentAction(EditorState& state, PendingDocumentAction action) {
  if (state.dirty() && !state.scripted) {
    state.pending_action = std::move(action);
    state.unsaved_prompt_requested = true;
    return;
  }
  performDocumentAction(state, action);
}

void performDocumentAction(EditorState& state, const PendingDocumentAction& action) {
  switch (action.kind) {
    case PendingDocumentAction::Kind::Quit: state.quit_confirmed = true; break;
    case PendingDocumentAction::Kind::New: newDocument(state); break;
    case PendingDocumentAction::Kind::Open: openDocument(state, action.path); break;
    case PendingDocumentAction::Kind::None: break;
  }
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
