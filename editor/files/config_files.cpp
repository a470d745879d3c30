#include "editor/files/config_files.hpp"

#include <filesystem>
#include <system_error>

#include "core/io/atomic_write.hpp"

namespace gac::editor {

std::string configFile(const EditorState& state, const std::string& name) {
  if (state.user_paths.config_dir.empty()) return {};
  return (std::filesystem::path(state.user_paths.config_dir) / name).string();
}

void storeConfigFile(EditorState& state, const std::string& file, const std::string& content, const std::string& what) {
  std::error_code ignored;
  std::filesystem::create_directories(state.user_paths.config_dir, ignored);
  if (io::writeFileAtomically(file, content).hasErrors()) state.setStatus("Cannot store " + what + " in " + file);
}

}  // namespace gac::editor
