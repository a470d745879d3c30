#include "editor/editor_state.hpp"

#include "editor/validation_view.hpp"

namespace gac::editor {

bool sameDocumentContent(const Project& a, const Project& b) {
  return a.name == b.name && a.structure == b.structure && a.task == b.task && a.evolution == b.evolution &&
         a.scene == b.scene;
}

void EditorState::replaceDocument(Project document, std::string path) {
  project = std::move(document);
  document_path = std::move(path);
  ++document_serial;
  camera = OrbitCamera::fromView(project.view);
  selection.clear();
  active_pose = {};
  active_pose_body.clear();
  timeline_time = 0.0;
  undo_stack_.clear();
  committed_ = project;
  saved_ = project;
  pending_label_.clear();
  dirty_ = false;
  last_autosave_time = time_seconds;
  revalidate();
}

void EditorState::noteEdit(std::string label) { pending_label_ = std::move(label); }

bool EditorState::changedSinceCommit() const { return !sameDocumentContent(project, committed_); }

void EditorState::commitPendingEdit(bool interaction_active) {
  if (interaction_active || !changedSinceCommit()) return;
  undo_stack_.push(committed_, pending_label_.empty() ? "Edit" : pending_label_);
  pending_label_.clear();
  committed_ = project;
  dirty_ = !sameDocumentContent(project, saved_);
  revalidate();
}

void EditorState::undo() {
  commitPendingEdit(false);
  if (auto previous = undo_stack_.undo(project)) {
    setStatus("Undid " + undo_stack_.redoLabel());
    restoreFromHistory(std::move(*previous));
  }
}

void EditorState::redo() {
  commitPendingEdit(false);
  if (auto next = undo_stack_.redo(project)) {
    setStatus("Redid " + undo_stack_.undoLabel());
    restoreFromHistory(std::move(*next));
  }
}

void EditorState::restoreFromHistory(Project restored) {
  restored.view = project.view;
  project = std::move(restored);
  committed_ = project;
  dirty_ = !sameDocumentContent(project, saved_);
  selection.clampTo(project.structure);
  revalidate();
}

void EditorState::markSaved(std::string path) {
  document_path = std::move(path);
  commitPendingEdit(false);
  saved_ = project;
  dirty_ = false;
}

void EditorState::revalidate() { diagnostics = validateForEditor(project); }

void EditorState::setStatus(std::string message) {
  status_message = std::move(message);
  status_message_time = time_seconds;
}

}  // namespace gac::editor
