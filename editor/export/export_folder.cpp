#include "editor/export/export_folder.hpp"

#include <filesystem>
#include <fstream>

#include "editor/files/config_files.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

constexpr const char* kExportFolderName = "export-folder.txt";

}  // namespace

void rememberExportFolder(EditorState& state, const std::string& exported_file) {
  std::error_code error;
  const fs::path folder = fs::absolute(fs::path(exported_file), error).parent_path();
  if (folder.empty()) return;
  state.export_folder = folder.string();
  const std::string file = configFile(state, kExportFolderName);
  if (!file.empty()) storeConfigFile(state, file, state.export_folder + "\n", "the export folder");
}

void loadExportFolder(EditorState& state) {
  const std::string file = configFile(state, kExportFolderName);
  if (file.empty()) return;
  std::ifstream in(file);
  std::string line;
  std::error_code error;
  if (std::getline(in, line) && fs::is_directory(line, error)) state.export_folder = line;
}

}  // namespace gac::editor
