#pragma once
// The editor's automation language: one command per line, `#` starts a comment.
//   frames N | click LABEL | ctrl+click LABEL | shift+click LABEL | click_at X Y | move X Y
//   drag X1 Y1 X2 Y2 | key COMBO | type TEXT | screenshot PATH | save PATH
//   wait_until generation N [timeout SECONDS] | wait_until stopped [timeout SECONDS] |
//   wait_until playing [timeout SECONDS] | drop PATH | close
//   real_time | wheel N

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/diagnostics.hpp"

namespace gac::editor {

/// A key with modifiers, e.g. "ctrl+shift+z"; `key` is a GLFW key code.
struct KeyCombo {
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
  int key = 0;
  friend bool operator==(const KeyCombo&, const KeyCombo&) = default;
};

/// Parses "ctrl+z", "f5", "1", "pagedown", "shift+up" (case-insensitive).
std::optional<KeyCombo> parseKeyCombo(std::string_view text);

enum class ScriptCommandKind {
  Frames,
  Click,
  ClickAt,
  Move,
  Drag,
  Key,
  Type,
  Screenshot,
  Save,
  WaitUntilGeneration,
  WaitUntilStopped,
  WaitUntilPlaying,
  WaitUntilPaused,
  Drop,
  Close,
  RealTime,
  Wheel
};

struct ScriptCommand {
  ScriptCommandKind kind = ScriptCommandKind::Frames;
  int line = 0;               // 1-based line in the script file
  std::string text;           // label, path or text to type
  int count = 0;              // frames, or the generation to wait for
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // window pixels
  KeyCombo key;               // key, and the modifiers held for clicks
  double timeout_seconds = 120.0;  // wait_until
};

/// Every command of a script, or a diagnostic naming the line that is not one.
Result<std::vector<ScriptCommand>> parseScript(std::string_view text, const std::string& file);

}  // namespace gac::editor
