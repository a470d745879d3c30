#include "editor/files/recent_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/io/atomic_write.hpp"
#include "editor/files/document_files.hpp"

namespace gac::editor {

namespace {

constexpr std::size_t kMaxRecentFiles = 10;
namespace fs = std::filesystem;

std::string recentFilesPath(const EditorState& state) {
  if (state.user_paths.config_dir.empty()) return {};
  return (fs::path(state.user_paths.config_dir) / "recent-files.txt").string();
}

void storeRecentFiles(EditorState& state) {
  std::string path = recentFilesPath(state);
  if (path.empty()) return;
  std::error_code ignored;
  fs::create_directories(state.user_paths.config_dir, ignored);
  std::string content;
  for (const std::string& file : state.recent_files) content += file + "\n";
  // Losing the history is not worth a dialog; the status bar says so.
  if (io::writeFileAtomically(path, content).hasErrors()) state.setStatus("Cannot store the recent files in " + path);
}

}  // namespace

void rememberRecentFile(EditorState& state, const std::string& path) {
  if (path.empty()) return;
  auto& recent = state.recent_files;
  std::erase(recent, path);
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
  storeRecentFiles(state);
}

void forgetRecentFile(EditorState& state, const std::string& path) {
  std::erase(state.recent_files, path);
  storeRecentFiles(state);
}

void clearRecentFiles(EditorState& state) {
  state.recent_files.clear();
  storeRecentFiles(state);
}

void loadRecentFiles(EditorState& state) {
  state.recent_files.clear();
  std::string path = recentFilesPath(state);
  if (path.empty()) return;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && state.recent_files.size() < kMaxRecentFiles)
    if (!line.empty() && std::find(state.recent_files.begin(), state.recent_files.end(), line) == state.recent_files.end())
      state.recent_files.push_back(line);
}

void openRecentFile(EditorState& state, const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) {
    forgetRecentFile(state, path);
    state.error_message = "Cannot open " + path + ":\nit no longer exists (moved, renamed or deleted), so it was "
                          "removed from the recent files.";
    return;
  }
  requestDocumentAction(state, {PendingDocumentAction::Kind::Open, path});
}

}  // namespace gac::editor
