#pragma once

// The drawing steps the Cairo plots (sweep plot, success map) share: lines, words, an image of
// a surface, and a vector file written beside its name and renamed.
// Private to sim/render: no Cairo type reaches a public header.

#include <cairo.h>

#include <functional>
#include <string>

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

/// Makes a vector surface writing to a stream (cairo_svg_surface_create_for_stream,
/// cairo_pdf_surface_create_for_stream).
using VectorSurfaceMaker = cairo_surface_t* (*)(cairo_write_func_t write, void* closure,
                                                double width, double height);

/// Paints `paint` onto a vector surface made by `make`, in memory, and writes it to `path`
/// atomically. Throws std::runtime_error when Cairo fails, io::IoError when the file cannot be
/// written.
void writeVectorPlot(const std::string& path, VectorSurfaceMaker make, int width, int height,
                     const std::function<void(cairo_t*)>& paint);

}  // namespace corridor::sim::render
