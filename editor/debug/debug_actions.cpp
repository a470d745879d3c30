#include "editor/debug/debug_actions.hpp"

#include <filesystem>

#include "editor/debug/structure_debug.hpp"

namespace gac::editor {

namespace fs = std::filesystem;

void toggleStructureDebugAction(EditorState& state) {
  if (state.debug) {
    state.debug.reset();
    state.setStatus("Structure debug stopped");
    return;
  }
  std::string error;
  auto session = StructureDebugSession::start(state.project, error);
  if (!session) {
    state.error_message = "Structure debug cannot start: the character does not compile.\n" + error;
    return;
  }
  state.debug = std::move(session);
  state.setStatus("Structure debug: F5 ragdoll, 1/2 joint, 3/4/5 velocity more/less/zero, F4/F3 save/load");
}

void ragdollAction(EditorState& state) {
  if (!state.debug) {
    toggleStructureDebugAction(state);
    if (!state.debug) return;
  }
  state.debug->toggleRagdoll();
  state.setStatus(state.debug->ragdoll() ? "Ragdoll: every motor off" : "Motors on");
}

std::string environmentFilePath(const EditorState& state, const std::string& file_name) {
  if (fs::path(file_name).is_absolute()) return file_name;
  std::error_code error;
  fs::path folder = state.document_path.empty() ? fs::current_path(error) : fs::path(state.document_path).parent_path();
  return (folder / file_name).string();
}

void saveEnvironmentAction(EditorState& state) {
  if (!state.debug) return;
  std::string path = environmentFilePath(state, state.project.evolution.save_environment_file);
  std::string error;
  if (state.debug->saveEnvironment(path, error)) state.setStatus("Saved the environment to " + path);
  else state.error_message = "Cannot save the environment:\n" + error;
}

void loadEnvironmentAction(EditorState& state) {
  if (!state.debug) return;
  std::string path = environmentFilePath(state, state.project.evolution.load_environment_file);
  std::error_code ignored;
  if (!fs::exists(path, ignored)) path = environmentFilePath(state, state.project.evolution.save_environment_file);
  std::string error;
  if (state.debug->loadEnvironment(path, error)) state.setStatus("Loaded the environment from " + path);
  else state.error_message = "Cannot load the environment:\n" + error;
}

void updateStructureDebug(EditorState& state, double seconds) {
  if (!state.debug) return;
  if (!sameDocumentContent(state.debug->project(), state.project)) {
    state.debug.reset();
    state.setStatus("The character changed: structure debug stopped (F5 starts it again)");
    return;
  }
  state.debug->advance(seconds);
}

}  // namespace gac::editor
