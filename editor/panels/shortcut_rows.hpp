#pragma once
// What the Help window lists: every mouse action and key of the editor, in words.

#include <span>

namespace gac::editor {

struct ShortcutRow {
  const char* what;  // "Structure debug"
  const char* keys;  // what to press and what it does
};

/// The rows of Help > Keyboard shortcuts and about, in the order shown.
std::span<const ShortcutRow> shortcutRows();

}  // namespace gac::editor
