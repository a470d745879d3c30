#pragma once
// Command-line options of gac-editor.

#include <optional>
#include <string>
#include <vector>

namespace gac::editor {

struct EditorOptions {
  std::string project_path;       // opened at start; empty = a new document
  std::optional<long> frames;     // quit after this many frames
  std::string script_path;        // --script FILE
  std::string screenshot_path;    // --screenshot OUT.png: the last frame
  std::string dump_state_path;    // --dump-state OUT.json at exit
  std::string frame_stats_path;   // --frame-stats OUT.json at exit
  bool headless = false;          // --headless: EGL surfaceless, no window
  std::string config_dir;         // --config-dir DIR: recent files and recovery files (default: XDG, not in scripted runs)
  std::optional<double> autosave_seconds;  // --autosave-seconds S: autosave interval (default 120 s)
  int width = 1280;               // window pixels
  int height = 720;
  bool full_redraw = false;       // --full-redraw: every frame repaints the whole window (frame_painter.hpp)
  bool size_given = false;        // --size: the window's size from the last session is not used
  bool show_help = false;

  /// Runs without a person: no imgui.ini, fixed time step, and no user files unless
  /// --config-dir names a folder for them.
  bool automated() const { return frames.has_value() || !script_path.empty() || headless; }
};

/// Parses argv; on a usage error returns nothing and fills `error`.
std::optional<EditorOptions> parseEditorOptions(const std::vector<std::string>& arguments, std::string& error);
/// The --help text.
std::string editorUsage();

}  // namespace gac::editor
