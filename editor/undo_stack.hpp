#pragma once
// Snapshot-based undo: each entry is the whole document as it was before an edit.
// Documents are small (tens of bodies), so copies are cheaper than command objects
// and make every edit undoable by construction.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/model/project.hpp"

namespace gac::editor {

class UndoStack {
 public:
  explicit UndoStack(std::size_t capacity = 256) : capacity_(capacity) {}

  /// Records `before` (the document before the edit named `label`); forgets the redo history.
  void push(Project before, std::string label);
  /// The document to go back to; `current` moves onto the redo history. Nothing when empty.
  std::optional<Project> undo(Project current);
  /// The document to go forward to; `current` moves back onto the undo history.
  std::optional<Project> redo(Project current);

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  /// Name of the edit Undo would revert ("" when none).
  const std::string& undoLabel() const;
  /// Name of the edit Redo would repeat ("" when none).
  const std::string& redoLabel() const;
  std::size_t undoCount() const { return undo_.size(); }
  std::size_t redoCount() const { return redo_.size(); }
  void clear();

 private:
  struct Entry {
    Project project;
    std::string label;
  };
  /// undo() and redo(): the newest entry of `from` gives its document back; `current` goes
  /// onto `to` under that entry's label. Nothing when `from` is empty.
  static std::optional<Project> step(std::vector<Entry>& from, std::vector<Entry>& to, Project current);

  std::vector<Entry> undo_;
  std::vector<Entry> redo_;
  std::size_t capacity_;
};

}  // namespace gac::editor
