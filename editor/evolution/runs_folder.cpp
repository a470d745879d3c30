#include "editor/evolution/runs_folder.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include "editor/files/config_files.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

constexpr const char* kRunFoldersName = "run-folders.txt";

/// Document path -> chosen runs folder, as the file has them.
std::map<std::string, std::string> rememberedFolders(const std::string& file) {
  std::map<std::string, std::string> folders;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (const auto tab = line.find('\t'); tab != std::string::npos && tab > 0 && tab + 1 < line.size())
      folders[line.substr(0, tab)] = line.substr(tab + 1);
  return folders;
}

std::string documentKey(const EditorState& state) {
  std::error_code error;
  return state.document_path.empty() ? "" : fs::absolute(state.document_path, error).lexically_normal().string();
}

}  // namespace

fs::path documentFolder(const EditorState& state) {
  if (state.document_path.empty()) return fs::current_path();
  return fs::absolute(state.document_path).parent_path();
}

std::string defaultRunsFolder(const EditorState& state) {
  if (state.document_path.empty()) {
    const fs::path base = !state.user_paths.config_dir.empty() ? fs::path(state.user_paths.config_dir) / "runs"
                                                               : fs::temp_directory_path() / "gac-runs";
    return (base / "untitled").lexically_normal().string();
  }
  std::string name = fs::path(state.document_path).filename().string();
  for (const char* suffix : {".gac.json", ".json"})
    if (name.size() > std::string(suffix).size() && name.ends_with(suffix)) {
      name.resize(name.size() - std::string(suffix).size());
      break;
    }
  return (documentFolder(state) / (name + ".runs")).lexically_normal().string();
}

std::string runsFolder(const EditorState& state) {
  return state.runs_folder.empty() ? defaultRunsFolder(state) : state.runs_folder;
}

void rememberRunsFolder(EditorState& state) {
  if (state.runs_folder == defaultRunsFolder(state)) state.runs_folder.clear();
  const std::string file = configFile(state, kRunFoldersName), key = documentKey(state);
  if (file.empty() || key.empty()) return;
  std::map<std::string, std::string> folders = rememberedFolders(file);
  const auto known = folders.find(key);
  if (state.runs_folder.empty() ? known == folders.end() : known != folders.end() && known->second == state.runs_folder)
    return;  // the file says so already
  if (state.runs_folder.empty()) folders.erase(key);
  else folders[key] = state.runs_folder;
  std::string content;
  for (const auto& [document, chosen] : folders) content += document + "\t" + chosen + "\n";
  storeConfigFile(state, file, content, "the runs folder");
}

std::string newRunDirectory(const EditorState& state) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const fs::path folder = runsFolder(state);
  const std::string leaf = std::string(stamp) + "-seed" + std::to_string(state.project.evolution.ga.seed);
  // Two starts within a second get their own folders.
  fs::path directory = folder / leaf;
  for (int extra = 2; fs::exists(directory); ++extra) directory = folder / (leaf + "-" + std::to_string(extra));
  return directory.lexically_normal().string();
}

void chooseRunsFolder(EditorState& state, const std::string& typed) {
  const auto first = typed.find_first_not_of(" \t");
  const std::string trimmed = first == std::string::npos ? "" : typed.substr(first, typed.find_last_not_of(" \t") - first + 1);
  std::string folder = trimmed.empty() ? "" : (documentFolder(state) / trimmed).lexically_normal().string();
  if (folder.size() > 1 && folder.ends_with('/')) folder.pop_back();
  state.runs_folder = folder;
  rememberRunsFolder(state);
}

void loadRunsFolder(EditorState& state) {
  state.runs_folder.clear();
  const std::string file = configFile(state, kRunFoldersName), key = documentKey(state);
  if (file.empty() || key.empty()) return;
  const std::map<std::string, std::string> folders = rememberedFolders(file);
  if (const auto found = folders.find(key); found != folders.end()) state.runs_folder = found->second;
}

}  // namespace gac::editor
