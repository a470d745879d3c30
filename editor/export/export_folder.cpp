#include "editor/export/export_folder.hpp"

#include <filesystem>
#include <fstream>

#include "core/io/atomic_write.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

std::string exportFolderFile(const EditorState& state) {
  if (state.user_paths.config_dir.empty()) return {};
  return (fs::path(state.user_paths.config_dir) / "export-folder.txt").string();
}

}  // namespace

void rememberExportFolder(EditorState& state, const std::string& exported_file) {
  std::error_code error;
  const fs::path folder = fs::absolute(fs::path(exported_file), error).parent_path();
  if (folder.empty()) return;
  state.export_folder = folder.string();
  const std::string file = exportFolderFile(state);
  if (file.empty()) return;
  fs::create_directories(state.user_paths.config_dir, error);
  if (io::writeFileAtomically(file, state.export_folder + "\n").hasErrors())
    state.setStatus("Cannot store the export folder in " + file);
}

void loadExportFolder(EditorState& state) {
  const std::string file = exportFolderFile(state);
  if (file.empty()) return;
  std::ifstream in(file);
  std::string line;
  std::error_code error;
  if (std::getline(in, line) && fs::is_directory(line, error)) state.export_folder = line;
}

}  // namespace gac::editor
