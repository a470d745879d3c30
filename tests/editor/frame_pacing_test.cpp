#include "editor/app/frame_pacing.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

TEST(FramePacing, AStillViewWaitsForInput) {
  FramePause pause = nextFramePause({}, kDefaultEvolvingFrameRate, 0.001);
  EXPECT_TRUE(pause.until_input);
  EXPECT_GT(pause.seconds, 0.1);
  // A run going without an animation shown: its numbers change once per generation.
  FrameDemand running;
  running.evolution_running = true;
  pause = nextFramePause(running, kDefaultEvolvingFrameRate, 0.001);
  EXPECT_TRUE(pause.until_input);
  EXPECT_GT(pause.seconds, 0.1);
}

TEST(FramePacing, AnAnimationIsDrawnAtItsOwnRateAtMostSixtyAFrame) {
  FrameDemand playing;
  playing.animation_rate_hz = 30.0;
  FramePause pause = nextFramePause(playing, 0, 0.010);
  EXPECT_FALSE(pause.until_input);
  EXPECT_NEAR(pause.seconds, 1.0 / 30.0 - 0.010, 1e-9);
  playing.animation_rate_hz = 240.0;  // 60 Hz at 4x speed: still no more than 60 frames a second
  EXPECT_NEAR(nextFramePause(playing, 0, 0.004).seconds, 1.0 / 60.0 - 0.004, 1e-9);
  // A frame that took longer than the interval is followed at once.
  EXPECT_EQ(nextFramePause(playing, 0, 0.050).seconds, 0.0);
}

TEST(FramePacing, WhileEvolvingTheChosenRateCapsEveryFrame) {
  FrameDemand demand;
  demand.animation_rate_hz = 60.0;
  demand.evolution_running = true;
  EXPECT_NEAR(nextFramePause(demand, 15, 0.0).seconds, 1.0 / 15.0, 1e-9);
  EXPECT_NEAR(nextFramePause(demand, 0, 0.0).seconds, 1.0 / 60.0, 1e-9);  // no limit but the animation's
  demand.animation_rate_hz = 0.0;
  demand.interacting = true;  // orbiting the camera while the run goes
  EXPECT_NEAR(nextFramePause(demand, 30, 0.0).seconds, 1.0 / 30.0, 1e-9);
  demand.evolution_running = false;
  EXPECT_NEAR(nextFramePause(demand, 30, 0.0).seconds, 1.0 / 60.0, 1e-9);
}

}  // namespace
}  // namespace gac::editor
