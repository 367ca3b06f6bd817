#pragma once

#include <string_view>

#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

// The words on every picture: DejaVu Sans drawn by Cairo through FreeType (see cairo_typeface.h),
// anti-aliased, at a size given as a whole scale of the line metrics below, so that layouts can
// reserve rows and columns for text.

/// Height of a line's capitals and descenders at scale 1, in pixels: text drawn at (x, y) has its
/// capitals' tops at y and its baseline at y + 7.
inline constexpr int kGlyphHeight = 8;
/// Vertical distance from one line of text to the next at scale 1, in pixels.
inline constexpr int kLineAdvance = 10;
/// The font size at scale 1, pixels per em: DejaVu's capitals (0.729 em) are then 7 pixels tall.
inline constexpr double kEmPx = 9.6;

/// Draws `text` (UTF-8; a byte that starts no valid sequence draws as '?') with the top-left of its
/// first line at pixel (x, y), the font `scale` times kEmPx; '\n' starts a new line at x. Clipped
/// to the image.
void drawText(RgbImage& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);

/// Like drawText, on a filled rectangle `pad` pixels larger on each side, so that labels stay
/// legible over any picture.
void drawLabel(RgbImage& image, int x, int y, std::string_view text, Rgb colour, Rgb background,
               int scale = 1, int pad = 2);

/// Width in pixels of the widest line of `text` drawn at `scale` (0 for empty text).
[[nodiscard]] int textWidth(std::string_view text, int scale = 1);

/// Height in pixels of `text` drawn at `scale`: a line advance per line but the last, which is
/// kGlyphHeight.
[[nodiscard]] int textHeight(std::string_view text, int scale = 1);

}  // namespace corridor::sim::render
