#include "editor/undo_stack.hpp"

namespace gac::editor {

namespace {
const std::string kNoLabel;
}

void UndoStack::push(Project before, std::string label) {
  undo_.push_back({std::move(before), std::move(label)});
  if (undo_.size() > capacity_) undo_.erase(undo_.begin());
  redo_.clear();
}

std::optional<Project> UndoStack::undo(Project current) { return step(undo_, redo_, std::move(current)); }

std::optional<Project> UndoStack::redo(Project current) { return step(redo_, undo_, std::move(current)); }

std::optional<Project> UndoStack::step(std::vector<Entry>& from, std::vector<Entry>& to, Project current) {
  if (from.empty()) return std::nullopt;
  Entry entry = std::move(from.back());
  from.pop_back();
  to.push_back({std::move(current), entry.label});
  return std::move(entry.project);
}

const std::string& UndoStack::undoLabel() const { return undo_.empty() ? kNoLabel : undo_.back().label; }
const std::string& UndoStack::redoLabel() const { return redo_.empty() ? kNoLabel : redo_.back().label; }

void UndoStack::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace gac::editor
