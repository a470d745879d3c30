#include "editor/app/window_placement.hpp"

#include <algorithm>

namespace gac::editor {

namespace {

double overlap(double a, double a_size, double b, double b_size) {
  return std::min(a + a_size, b + b_size) - std::max(a, b);
}

}  // namespace

PixelRect visibleWindowRect(const PixelRect& wanted, const std::vector<PixelRect>& screens) {
  if (screens.empty()) return wanted;
  for (const PixelRect& screen : screens) {
    const double across = overlap(wanted.x, wanted.width, screen.x, screen.width);
    const double down = overlap(wanted.y, wanted.height, screen.y, screen.height);
    const double needed_across = std::min(kVisibleWindowPixels, wanted.width);
    const double needed_down = std::min(kVisibleWindowPixels, wanted.height);
    // The top edge (title bar) must be on the screen too.
    if (across >= needed_across && down >= needed_down && wanted.y >= screen.y && wanted.y < screen.y + screen.height)
      return wanted;
  }
  const PixelRect& screen = screens.front();
  PixelRect placed = wanted;
  placed.width = std::min(wanted.width, screen.width);
  placed.height = std::min(wanted.height, screen.height);
  placed.x = screen.x + (screen.width - placed.width) / 2.0;
  placed.y = screen.y + (screen.height - placed.height) / 2.0;
  return placed;
}

}  // namespace gac::editor
