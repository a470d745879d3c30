#pragma once
// GAC's own tiny bitmap font for pictures drawn without a display: 5x7 pixel glyphs for
// digits, capital letters (small letters are drawn as capitals) and the punctuation plots
// need. Unknown characters draw as a hollow box.

#include <array>
#include <cstdint>

namespace gac::exports {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // glyph width plus one pixel of spacing

/// Seven rows of the glyph for `c`, bit 4 the leftmost pixel.
std::array<std::uint8_t, kGlyphHeight> glyphRows(char c);

}  // namespace gac::exports
