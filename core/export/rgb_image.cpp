#include "core/export/rgb_image.hpp"

#include <algorithm>
#include <cmath>

#include "core/export/bitmap_font.hpp"

namespace gac::exports {

namespace {

/// Calls pixel(along, column, row) for every lit pixel of the glyphs of `text`: (column, row)
/// in its glyph, `along` the glyph's start in pixels from the first glyph's (unscaled).
template <typename Pixel>
void forEachGlyphPixel(std::string_view text, Pixel pixel) {
  int along = 0;
  for (char c : text) {
    const auto rows = glyphRows(c);
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int column = 0; column < kGlyphWidth; ++column)
        if (rows[static_cast<std::size_t>(row)] & (1u << (kGlyphWidth - 1 - column))) pixel(along, column, row);
    along += kGlyphAdvance;
  }
}

}  // namespace

RgbImage::RgbImage(int width, int height, Rgb background)
    : width_(std::max(width, 0)), height_(std::max(height, 0)),
      pixels_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3) {
  fillRect(0, 0, width_, height_, background);
}

Rgb RgbImage::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {};
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3;
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
}

void RgbImage::set(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3;
  pixels_[i] = colour.r;
  pixels_[i + 1] = colour.g;
  pixels_[i + 2] = colour.b;
}

void RgbImage::fillRect(int x0, int y0, int x1, int y1, Rgb colour) {
  x0 = std::clamp(x0, 0, width_), x1 = std::clamp(x1, 0, width_);
  y0 = std::clamp(y0, 0, height_), y1 = std::clamp(y1, 0, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, colour);
}

void RgbImage::drawDot(double x, double y, Rgb colour, int size) {
  const int left = static_cast<int>(std::lround(x)) - (size - 1) / 2;
  const int top = static_cast<int>(std::lround(y)) - (size - 1) / 2;
  fillRect(left, top, left + size, top + size, colour);
}

void RgbImage::drawLine(double x0, double y0, double x1, double y1, Rgb colour, int thickness) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  // Steps of at most half a pixel along the longer axis, a square brush at each.
  const double steps = std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)) * 2.0);
  if (steps > 1e6) return;  // far outside any picture
  for (int i = 0; i <= static_cast<int>(steps); ++i) {
    const double t = steps > 0 ? i / steps : 0.0;
    drawDot(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, colour, thickness);
  }
}

void RgbImage::drawText(int x, int y, std::string_view text, Rgb colour, int scale) {
  forEachGlyphPixel(text, [&](int along, int column, int row) {
    const int left = x + (along + column) * scale, top = y + row * scale;
    fillRect(left, top, left + scale, top + scale, colour);
  });
}

void RgbImage::drawTextUp(int x, int y, std::string_view text, Rgb colour, int scale) {
  // Glyph pixel (column, row) lands at (x + row, y - column): the glyph's top faces left.
  forEachGlyphPixel(text, [&](int along, int column, int row) {
    const int left = x + row * scale, bottom = y - (along + column) * scale;
    fillRect(left, bottom - scale, left + scale, bottom, colour);
  });
}

void RgbImage::paste(const RgbImage& other, int x, int y) {
  for (int row = 0; row < other.height(); ++row)
    for (int column = 0; column < other.width(); ++column) set(x + column, y + row, other.at(column, row));
}

int textWidth(std::string_view text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

int textHeight(int scale) { return kGlyphHeight * scale; }

}  // namespace gac::exports
