#pragma once
// Plays a parsed script into ImGui, one frame at a time: it writes the mouse and keys
// into ImGuiIO between the platform backend's NewFrame and ImGui::NewFrame, the way a
// user would produce them (hover, press, release on the next frame).

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "editor/script/script.hpp"
#include "editor/script/widget_registry.hpp"

struct ImGuiIO;

namespace gac::editor {

struct EvolutionStatusView;

/// What the application must do for the script this frame.
struct ScriptFrameActions {
  std::optional<std::string> screenshot_path;  // capture this frame once rendered
  std::optional<std::string> save_path;        // save the document before drawing
  std::optional<std::string> dropped_path;     // a file dropped onto the window
  bool close_window = false;                   // the window's close button
};

class ScriptPlayer {
 public:
  ScriptPlayer(std::vector<ScriptCommand> commands, std::string file);

  /// Writes this frame's input into `io` and says what else the frame must do.
  ScriptFrameActions beginFrame(ImGuiIO& io, const WidgetRegistry& registry, const EvolutionStatusView& evolution);
  /// True once every command has run.
  bool finished() const { return next_ >= commands_.size() && !failure_; }
  /// Why the script stopped early ("FILE:LINE: ..."), if it did.
  const std::optional<std::string>& failure() const { return failure_; }
  /// From its `real_time` command on, frames follow the wall clock and are paced as in a
  /// person's session (benchmarks); before it, every frame is a fixed step drawn at once.
  bool realTime() const { return real_time_; }
  /// Ends the script with an error about the current command (e.g. a failed save).
  void fail(const std::string& message);

 private:
  void finishCommand();
  void releaseKeys(ImGuiIO& io);

  std::vector<ScriptCommand> commands_;
  std::string file_;
  std::size_t next_ = 0;       // command being played
  int step_ = 0;               // frame within it
  int lookup_retries_ = 0;     // frames spent waiting for a label to appear
  double mouse_x_ = -1, mouse_y_ = -1;
  bool mouse_down_ = false;
  std::optional<KeyCombo> held_keys_;
  std::optional<std::chrono::steady_clock::time_point> wait_started_;
  std::optional<std::string> failure_;
  bool real_time_ = false;
};

}  // namespace gac::editor
