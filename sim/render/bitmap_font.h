#pragma once

#include <string_view>

#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

/// Width of one glyph of the built-in font, in font pixels.
inline constexpr int kGlyphWidth = 5;
/// Height of one glyph of the built-in font (capitals and digits; descenders use the 8th row).
inline constexpr int kGlyphHeight = 8;
/// Horizontal distance from one character to the next, in font pixels (one column of spacing).
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;
/// Vertical distance from one line of text to the next, in font pixels.
inline constexpr int kLineAdvance = kGlyphHeight + 2;

/// Draws `text` in the built-in 5x7 font (printable ASCII; anything else draws as '?') with the
/// top-left corner of its first glyph at pixel (x, y). Each font pixel is a `scale` x `scale`
/// block (scale at least 1); '\n' starts a new line at x. Clipped to the image.
void drawText(RgbImage& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);

/// Like drawText, on a filled rectangle `pad` pixels larger on each side, so that labels stay
/// legible over any picture.
void drawLabel(RgbImage& image, int x, int y, std::string_view text, Rgb colour, Rgb background,
               int scale = 1, int pad = 2);

/// Width in pixels of the widest line of `text` drawn at `scale` (0 for empty text).
[[nodiscard]] int textWidth(std::string_view text, int scale = 1);

/// Height in pixels of `text` drawn at `scale`: its lines times the line advance, less the
/// spacing under the last line.
[[nodiscard]] int textHeight(std::string_view text, int scale = 1);

}  // namespace corridor::sim::render
