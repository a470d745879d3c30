#pragma once
// A small CPU raster for pictures made without a display (plots): an RGB buffer, top row
// first, with filled rectangles, thick lines, dots and text in the built-in bitmap font.
// No anti-aliasing: every drawn pixel has exactly the colour asked for.

#include <cstdint>
#include <string_view>
#include <vector>

namespace gac::exports {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class RgbImage {
 public:
  RgbImage(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  /// width x height x 3 bytes, RGB, top row first.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  std::vector<std::uint8_t>& pixels() { return pixels_; }

  Rgb at(int x, int y) const;
  /// Sets one pixel; outside the image nothing happens.
  void set(int x, int y, Rgb colour);
  /// The pixels x0 <= x < x1, y0 <= y < y1 (clipped).
  void fillRect(int x0, int y0, int x1, int y1, Rgb colour);
  /// A line `thickness` pixels wide between two points (pixel centres, may be fractional).
  void drawLine(double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
  /// A filled square dot of side `size` centred on (x, y).
  void drawDot(double x, double y, Rgb colour, int size = 3);
  /// Text with its top-left corner at (x, y), glyphs `scale` times the font's 5x7 pixels.
  void drawText(int x, int y, std::string_view text, Rgb colour, int scale = 1);
  /// The same text rotated a quarter turn counter-clockwise (reads bottom to top), with
  /// the bottom-left corner of its first glyph at (x, y).
  void drawTextUp(int x, int y, std::string_view text, Rgb colour, int scale = 1);
  /// Copies `other` with its top-left corner at (x, y) (clipped).
  void paste(const RgbImage& other, int x, int y);

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
};

/// Width in pixels of `text` drawn at `scale`.
int textWidth(std::string_view text, int scale = 1);
/// Height in pixels of a line of text at `scale`.
int textHeight(int scale = 1);

}  // namespace gac::exports
