#pragma once
// A built-in 5 x 7 pixel font for overlays (digits, capitals, the punctuation figures need).

#include <array>
#include <cstdint>

namespace autoscan::render::detail {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;

/// Rows of one glyph from the top; bit 4 is the leftmost pixel.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

/// The glyph of `c`: lower case drawn as upper case; a character without one draws as '?'.
const Glyph& GlyphOf(char c);
/// True when `c` (or its upper case) has its own glyph.
bool HasGlyph(char c);

}  // namespace autoscan::render::detail
