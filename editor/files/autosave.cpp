#include "editor/files/autosave.hpp"

#include <filesystem>

#include "core/io/project_files.hpp"
#include "core/util/hashing.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

/// A stable name for a path (std::hash may differ between builds).
std::string pathHash(const std::string& text) {
  Fnv1a64 hash;
  hash.add(text);
  return toHex(hash.value());
}

/// "3dof" for ".../3dof.gac.json".
std::string documentStem(const std::string& document_path) {
  std::string name = fs::path(document_path).filename().string();
  if (io::isProjectJsonPath(name)) name.resize(name.size() - io::kProjectFileSuffix.size());
  return name;
}

}  // namespace

std::string recoveryPath(const EditorState& state) {
  if (state.user_paths.config_dir.empty()) return {};
  fs::path folder = fs::path(state.user_paths.config_dir) / "recovery";
  std::string name = state.document_path.empty()
                         ? "untitled"
                         : documentStem(state.document_path) + "-" + pathHash(state.document_path);
  return (folder / (name + std::string(io::kProjectFileSuffix))).string();
}

void autosaveIfDue(EditorState& state) {
  if (!state.dirty() || state.time_seconds - state.last_autosave_time < state.autosave_interval) return;
  state.last_autosave_time = state.time_seconds;
  std::string path = recoveryPath(state);
  if (path.empty()) return;
  std::error_code ignored;
  fs::create_directories(fs::path(path).parent_path(), ignored);
  Project snapshot = state.project;
  snapshot.view = state.camera.toView();
  Diagnostics problems = io::saveProjectJson(snapshot, path);  // temp file + rename: a crash leaves the old one
  state.setStatus(problems.hasErrors() ? "Autosave failed: " + problems.toString() : "Autosaved (recovery/" + fs::path(path).filename().string() + " in the config folder)");
}

void offerRecoveryIfNewer(EditorState& state) {
  state.recovery = {};
  std::string path = recoveryPath(state);
  std::error_code error;
  if (path.empty() || !fs::is_regular_file(path, error)) return;
  if (!state.document_path.empty()) {
    auto document_time = fs::last_write_time(state.document_path, error);
    if (error || fs::last_write_time(path, error) <= document_time || error) return;  // the file was saved since
  }
  state.recovery = {path, true};
}

bool recoverOfferedAutosave(EditorState& state) {
  std::string path = std::exchange(state.recovery.path, {});
  Result<Project> recovered = io::loadProject(path);
  if (!recovered) {
    state.error_message = "Cannot recover from " + path + ":\n" + recovered.diagnostics().toString();
    return false;
  }
  state.commitPendingEdit(false);
  state.project = std::move(recovered).value();
  state.camera = OrbitCamera::fromView(state.project.view);
  state.selection.clear();
  state.noteEdit("Recover autosave");
  state.commitPendingEdit(false);
  state.setStatus("Recovered the autosaved changes; save to keep them");
  return true;
}

void discardOfferedAutosave(EditorState& state) {
  std::error_code ignored;
  fs::remove(std::exchange(state.recovery.path, {}), ignored);
  state.setStatus("Discarded the autosaved changes");
}

void removeRecoveryFile(const EditorState& state) {
  std::string path = recoveryPath(state);
  std::error_code ignored;
  if (!path.empty()) fs::remove(path, ignored);
}

}  // namespace gac::editor
