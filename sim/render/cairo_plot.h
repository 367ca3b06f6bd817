#pragma once

// The drawing steps the Cairo plots (sweep plot, success map) share: lines, words, an image of
// a surface, and a vector file written beside its name and renamed.
// Private to sim/render: no Cairo type reaches a public header.

#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "sim/render/plot_files.h"
#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

/// The plots' text scale: 10 x 16 pixel glyphs read well at the README's display width.
inline constexpr int kPlotTextScale = 2;

/// Sets the source colour.
void setColour(cairo_t* cr, Rgb c);
/// A straight stroke from (x0, y0) to (x1, y1).
void line(cairo_t* cr, double x0, double y0, double x1, double y1, Rgb colour, double width);
/// `text` with its capitals' top-left at (x, y), as drawText places it, at kPlotTextScale.
void words(cairo_t* cr, double x, double y, const std::string& text, Rgb colour);
/// Cairo's 32-bit pixels (0xXXRRGGBB in native order) as RGB.
[[nodiscard]] RgbImage rgbOf(cairo_surface_t* surface, int width, int height);
/// Paints `paint` onto an image surface of width x height and returns its pixels.
[[nodiscard]] RgbImage paintImage(int width, int height,
                                  const std::function<void(cairo_t*)>& paint);

/// Paints `paint` as `stem`.png, `stem`.svg and `stem`.pdf (vector, 1 px = 1 pt, the font
/// embedded), each encoded in memory and written atomically; a file the disk refuses does not
/// keep the others from being written. Throws std::runtime_error when Cairo fails.
[[nodiscard]] PlotFiles writePlotFiles(const std::string& stem, int width, int height,
                                       const std::function<void(cairo_t*)>& paint);

}  // namespace corridor::sim::render
