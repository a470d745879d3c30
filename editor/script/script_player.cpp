#include "editor/script/script_player.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "editor/editor_state.hpp"

namespace gac::editor {

namespace {
constexpr int kDragSteps = 12;         // frames a drag takes between press and release
constexpr int kLabelLookupFrames = 3;  // frames to wait for a label to be drawn (menus open late)

/// One frame of a wait_until: whether its state is reached, else why it never will be (empty
/// while it still may) and what to say when its timeout passes.
struct WaitCheck {
  bool reached = false;
  std::string cannot_happen;
  std::string timed_out;
};

WaitCheck checkWait(const ScriptCommand& command, const EvolutionStatusView& evolution) {
  const std::string after = " after " + std::to_string(static_cast<int>(command.timeout_seconds)) + " s";
  const std::string at_generation = "generation " + std::to_string(evolution.generation);
  switch (command.kind) {
    case ScriptCommandKind::WaitUntilStopped:
      return {!evolution.running, "", "wait_until stopped: the evolution still runs" + after};
    case ScriptCommandKind::WaitUntilPaused:
      return {
          evolution.paused,
          evolution.running ? "" : "wait_until paused: the evolution ended before it paused (" + at_generation + ")",
          "wait_until paused: the evolution still runs" + after};
    case ScriptCommandKind::WaitUntilPlaying:
      return {evolution.animation_playing, "", "wait_until playing: no animation plays" + after};
    default: {  // WaitUntilGeneration, the only other wait
      const std::string what = "wait_until generation " + std::to_string(command.count);
      return {evolution.generation >= command.count,
              evolution.running ? "" : what + ": no evolution running (" + at_generation + ")",
              what + ": timed out" + after + " at " + at_generation};
    }
  }
}
}  // namespace

ScriptPlayer::ScriptPlayer(std::vector<ScriptCommand> commands, std::string file)
    : commands_(std::move(commands)), file_(std::move(file)) {}

void ScriptPlayer::fail(const std::string& message) {
  int line = next_ < commands_.size() ? commands_[next_].line : 0;
  failure_ = file_ + ":" + std::to_string(line) + ": " + message;
}

void ScriptPlayer::finishCommand() {
  ++next_;
  step_ = 0;
  lookup_retries_ = 0;
  wait_started_.reset();
}

void ScriptPlayer::releaseKeys(ImGuiIO& io) {
  if (!held_keys_) return;
  if (held_keys_->key > 0) io.KeysDown[held_keys_->key] = false;
  io.KeyCtrl = io.KeyShift = io.KeyAlt = false;
  io.KeysDown[GLFW_KEY_LEFT_CONTROL] = io.KeysDown[GLFW_KEY_LEFT_SHIFT] = io.KeysDown[GLFW_KEY_LEFT_ALT] = false;
  held_keys_.reset();
}

ScriptFrameActions ScriptPlayer::beginFrame(ImGuiIO& io, const WidgetRegistry& registry,
                                            const EvolutionStatusView& evolution) {
  ScriptFrameActions actions;
  releaseKeys(io);
  auto apply_mouse = [&] {
    io.MousePos = ImVec2(static_cast<float>(mouse_x_), static_cast<float>(mouse_y_));
    io.MouseDown[0] = mouse_down_;
    io.KeyCtrl = held_keys_ && held_keys_->ctrl;
    io.KeyShift = held_keys_ && held_keys_->shift;
  };
  if (failure_ || next_ >= commands_.size()) {
    mouse_down_ = false;
    apply_mouse();
    return actions;
  }
  const ScriptCommand& command = commands_[next_];
  switch (command.kind) {
    case ScriptCommandKind::Frames:
      if (step_++ >= command.count) {
        finishCommand();
        return beginFrame(io, registry, evolution);  // zero-length: run the next command now
      }
      break;
    case ScriptCommandKind::Click:
    case ScriptCommandKind::ClickAt: {
      if (step_ == 0) {
        if (command.kind == ScriptCommandKind::Click) {
          auto rect = registry.find(command.text);
          if (!rect) {
            if (++lookup_retries_ > kLabelLookupFrames) {
              fail("no widget labelled \"" + command.text + "\" was drawn");
              return actions;
            }
            break;  // give a just-opened menu a frame to appear
          }
          mouse_x_ = rect->centreX();
          mouse_y_ = rect->centreY();
        } else {
          mouse_x_ = command.x1;
          mouse_y_ = command.y1;
        }
        mouse_down_ = false;
      } else if (step_ == 1) {
        mouse_down_ = true;
      } else {
        mouse_down_ = false;
      }
      // Modifiers are held from the press to the release.
      if (step_ >= 1 && (command.key.ctrl || command.key.shift)) held_keys_ = KeyCombo{command.key.ctrl, command.key.shift, false, 0};
      if (++step_ > 2) finishCommand();
      break;
    }
    case ScriptCommandKind::Wheel:
      // One frame of wheel at the pointer, as a mouse's notches (negative scrolls down).
      io.MouseWheel = static_cast<float>(command.y1);
      finishCommand();
      break;
    case ScriptCommandKind::Move:
      // The pointer goes there without a press and stays (hovering) for the next frame.
      mouse_x_ = command.x1, mouse_y_ = command.y1, mouse_down_ = false;
      if (++step_ > 1) finishCommand();
      break;
    case ScriptCommandKind::Drag: {
      if (step_ == 0) {
        mouse_x_ = command.x1, mouse_y_ = command.y1, mouse_down_ = false;
      } else if (step_ <= kDragSteps + 1) {
        double t = static_cast<double>(step_ - 1) / kDragSteps;
        mouse_x_ = command.x1 + (command.x2 - command.x1) * t;
        mouse_y_ = command.y1 + (command.y2 - command.y1) * t;
        mouse_down_ = true;
      } else {
        mouse_x_ = command.x2, mouse_y_ = command.y2, mouse_down_ = false;
      }
      if (++step_ > kDragSteps + 2) finishCommand();
      break;
    }
    case ScriptCommandKind::Key:
      // Down for one frame, up for the next, so that a repeated key is pressed again.
      if (step_++ == 0) {
        held_keys_ = command.key;
        io.KeysDown[command.key.key] = true;
      } else {
        finishCommand();
      }
      break;
    case ScriptCommandKind::Type:
      io.AddInputCharactersUTF8(command.text.c_str());
      finishCommand();
      break;
    case ScriptCommandKind::Screenshot:
      actions.screenshot_path = command.text;
      finishCommand();
      break;
    case ScriptCommandKind::Save:
      actions.save_path = command.text;
      finishCommand();
      break;
    case ScriptCommandKind::Drop:
      actions.dropped_path = command.text;
      finishCommand();
      break;
    case ScriptCommandKind::Close:
      actions.close_window = true;
      finishCommand();
      break;
    case ScriptCommandKind::RealTime:
      real_time_ = true;
      finishCommand();
      return beginFrame(io, registry, evolution);
    case ScriptCommandKind::WaitUntilStopped:
    case ScriptCommandKind::WaitUntilPaused:
    case ScriptCommandKind::WaitUntilPlaying:
    case ScriptCommandKind::WaitUntilGeneration: {
      auto now = std::chrono::steady_clock::now();
      if (!wait_started_) wait_started_ = now;
      WaitCheck check = checkWait(command, evolution);
      if (check.reached) {
        finishCommand();
        return beginFrame(io, registry, evolution);
      }
      if (!check.cannot_happen.empty()) {
        fail(check.cannot_happen);
        return actions;
      }
      if (std::chrono::duration<double>(now - *wait_started_).count() > command.timeout_seconds) {
        fail(check.timed_out);
        return actions;
      }
      break;
    }
  }
  apply_mouse();
  if (held_keys_) {
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] = held_keys_->ctrl;
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] = held_keys_->shift;
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] = held_keys_->alt;
  }
  return actions;
}

}  // namespace gac::editor
