#include "editor/files/recent_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "editor/files/config_files.hpp"
#include "editor/files/document_files.hpp"

namespace gac::editor {

namespace {

constexpr std::size_t kMaxRecentFiles = 10;
constexpr const char* kRecentFilesName = "recent-files.txt";
namespace fs = std::filesystem;

void storeRecentFiles(EditorState& state) {
  const std::string path = configFile(state, kRecentFilesName);
  if (path.empty()) return;
  std::string content;
  for (const std::string& file : state.recent_files) content += file + "\n";
  storeConfigFile(state, path, content, "the recent files");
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
  const std::string path = configFile(state, kRecentFilesName);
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
