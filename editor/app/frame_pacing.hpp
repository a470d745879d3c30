#pragma once
// How often the main loop draws. Software GL draws every frame on the cores an evolution's
// workers need, so the editor draws only what changes: nothing while the view is still (it
// waits for input), an animation at its own frame rate (a 60 Hz recording needs 60 frames a
// second, not as many as the machine can draw), and, while an evolution runs, at most the
// frame rate the user chose in the Run tab (smoothness traded for evaluations/s).

namespace gac::editor {

/// The choices of the Run tab's "Frame rate while evolving" (frames per second; 0 = no limit).
inline constexpr int kEvolvingFrameRates[] = {15, 30, 60, 0};
/// The default: a frame of the humanoid's Run tab costs about 21 ms of CPU with software GL at
/// 1280x720 (editor and X server), so 15 frames a second take about 0.3 of a core and leave
/// the workers of a 2-core machine more than 0.8 of it; 30 would take 0.6 (docs/editor-evolution.md).
inline constexpr int kDefaultEvolvingFrameRate = 15;

/// What the next frame has to show.
struct FrameDemand {
  bool interacting = false;         // a drag, text input, structure debug: every frame changes
  double animation_rate_hz = 0.0;   // an animation plays: its frames per second of real time; 0: none
  bool evolution_running = false;   // live numbers change once per generation
};

/// How the main loop waits before its next frame.
struct FramePause {
  double seconds = 0.0;      // 0: draw at once
  bool until_input = false;  // true: any input ends the wait early; false: a fixed frame interval
};

/// The pause before the next frame, given the time already spent since the last frame began.
/// `evolving_frame_rate` caps the rate while an evolution runs (0 = no cap but the display's).
FramePause nextFramePause(const FrameDemand& demand, int evolving_frame_rate, double seconds_since_frame_start);

}  // namespace gac::editor
