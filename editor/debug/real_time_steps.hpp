#pragma once
// Structure debugging runs the simulation in real time: each editor frame's seconds become
// whole physics steps, the remainder carried to the next frame. The editor's loop, kept
// out of core's SimState, which only steps.

namespace gac::editor {

class RealTimeSteps {
 public:
  /// At most this much real time (seconds) is stepped per frame, so a stall cannot snowball.
  static constexpr double kMaxAdvance = 1.0;

  /// For a simulation of physics step `step` seconds.
  explicit RealTimeSteps(double step) : step_(step) {}
  /// How many physics steps `seconds` more of real time make, with what the earlier calls left.
  int advance(double seconds);
  /// Forgets the time not yet stepped (after the simulation is reset).
  void reset() { remainder_ = 0.0; }

 private:
  double step_;
  double remainder_ = 0.0;  // seconds not yet stepped
};

}  // namespace gac::editor
