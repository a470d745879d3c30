#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "editor/gui/plot.hpp"

namespace gac::editor::gui {
namespace {

TEST(PlotPoints, ALongRunCostsVerticesByThePlotsWidthNotByItsGenerations) {
  // 100,000 generations across 400 pixel columns, a value that zigzags within each column.
  std::vector<ImVec2> points;
  points.reserve(100000);
  for (int i = 0; i < 100000; ++i)
    points.emplace_back(10.0f + 400.0f * static_cast<float>(i) / 100000.0f,
                        50.0f + 20.0f * std::sin(static_cast<float>(i)));
  const std::vector<ImVec2> drawn = pointsToDraw(points);
  EXPECT_LE(drawn.size(), 4u * 401u);
  // The envelope survives: the lowest and highest values are drawn, and both ends.
  float lowest = drawn.front().y, highest = drawn.front().y;
  for (const ImVec2& point : drawn) {
    lowest = std::min(lowest, point.y);
    highest = std::max(highest, point.y);
  }
  EXPECT_NEAR(lowest, 30.0f, 0.01f);
  EXPECT_NEAR(highest, 70.0f, 0.01f);
  EXPECT_EQ(drawn.front().x, points.front().x);
  EXPECT_EQ(drawn.back().x, points.back().x);
  EXPECT_EQ(drawn.back().y, points.back().y);
  for (std::size_t i = 1; i < drawn.size(); ++i) EXPECT_GE(drawn[i].x, drawn[i - 1].x);
}

TEST(PlotPoints, AShortRunIsDrawnAsItIs) {
  // One point per few pixels (150 generations across 400 pixels): every point is kept.
  std::vector<ImVec2> points;
  points.reserve(150);
  for (int i = 0; i < 150; ++i) points.emplace_back(10.0f + 2.7f * static_cast<float>(i), static_cast<float>(i % 7));
  const std::vector<ImVec2> drawn = pointsToDraw(points);
  ASSERT_EQ(drawn.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(drawn[i].x, points[i].x);
    EXPECT_EQ(drawn[i].y, points[i].y);
  }
  EXPECT_TRUE(pointsToDraw({}).empty());
}

}  // namespace
}  // namespace gac::editor::gui
