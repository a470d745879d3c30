#include "editor/debug/real_time_steps.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

TEST(RealTimeSteps, WholeStepsOfTheFramesSeconds) {
  RealTimeSteps steps(1.0 / 240.0);
  EXPECT_EQ(steps.advance(0.25), 60);
  EXPECT_EQ(steps.advance(0.0), 0);
  EXPECT_EQ(steps.advance(-1.0), 0);  // time does not run backwards
}

TEST(RealTimeSteps, TheRemainderCarriesToTheNextFrame) {
  RealTimeSteps steps(0.01);
  EXPECT_EQ(steps.advance(0.015), 1);
  EXPECT_EQ(steps.advance(0.004), 0);
  EXPECT_EQ(steps.advance(0.001), 1);  // 0.005 + 0.004 + 0.001: one more step, within rounding
  steps.reset();
  EXPECT_EQ(steps.advance(0.009), 0);
  steps.reset();
  EXPECT_EQ(steps.advance(0.002), 0);  // the 0.009 was forgotten
}

TEST(RealTimeSteps, AStallAdvancesAtMostOneSecond) {
  RealTimeSteps steps(0.01);
  EXPECT_EQ(steps.advance(5.0), 100);
  EXPECT_EQ(steps.advance(0.0), 0);  // nothing of the stall is left over
}

}  // namespace
}  // namespace gac::editor
