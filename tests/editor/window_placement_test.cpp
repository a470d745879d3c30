#include "editor/app/window_placement.hpp"

#include <gtest/gtest.h>

namespace gac::editor {
namespace {

TEST(WindowPlacement, AWindowOnAScreenStaysWhereItWas) {
  const std::vector<PixelRect> screens{{0, 0, 1920, 1080}, {1920, 0, 1280, 1024}};
  PixelRect on_second{2000, 40, 1000, 700};
  PixelRect placed = visibleWindowRect(on_second, screens);
  EXPECT_EQ(placed.x, 2000);
  EXPECT_EQ(placed.y, 40);
  EXPECT_EQ(placed.width, 1000);
}

TEST(WindowPlacement, AWindowLeftOnAnUnpluggedScreenComesBackOntoTheFirst) {
  const std::vector<PixelRect> screens{{0, 0, 1280, 720}};
  PixelRect placed = visibleWindowRect({2000, 40, 1000, 700}, screens);
  EXPECT_EQ(placed.x, 140);
  EXPECT_EQ(placed.y, 10);
  EXPECT_EQ(placed.width, 1000);
  EXPECT_EQ(placed.height, 700);
}

TEST(WindowPlacement, AWindowLargerThanTheScreenIsShrunkOntoIt) {
  const std::vector<PixelRect> screens{{0, 0, 1280, 720}};
  PixelRect placed = visibleWindowRect({-3000, -200, 2560, 1440}, screens);
  EXPECT_EQ(placed.x, 0);
  EXPECT_EQ(placed.y, 0);
  EXPECT_EQ(placed.width, 1280);
  EXPECT_EQ(placed.height, 720);
  // Its title bar above the screen's top is not visible either.
  EXPECT_EQ(visibleWindowRect({100, -50, 800, 600}, screens).y, 60);
}

}  // namespace
}  // namespace gac::editor
