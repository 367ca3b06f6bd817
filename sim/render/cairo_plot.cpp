#include "sim/render/cairo_plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cstdint>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/io/io_error.h"
#include "sim/render/cairo_typeface.h"
#include "sim/render/text.h"

namespace corridor::sim::render {

void setColour(cairo_t* cr, Rgb c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void line(cairo_t* cr, double x0, double y0, double x1, double y1, Rgb colour, double width) {
  setColour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void words(cairo_t* cr, double x, double y, const std::string& text, Rgb colour) {
  useTypeface(cr, kEmPx * kPlotTextScale);
  setColour(cr, colour);
  cairo_move_to(cr, x, y + 7.0 * kPlotTextScale);
  cairo_show_text(cr, validUtf8(text).c_str());
}

RgbImage rgbOf(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t v = row[x];
      image.setPixel(x, y,
                     {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
                      static_cast<std::uint8_t>(v)});
    }
  }
  return image;
}

RgbImage paintImage(int width, int height, const std::function<void(cairo_t*)>& paint) {
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  {
    CairoContext cr(cairo_create(surface.get()));
    paint(cr.get());
  }
  return rgbOf(surface.get(), width, height);
}

namespace {

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

using StreamSurfaceMaker = cairo_surface_t* (*)(cairo_write_func_t write, void* closure,
                                                double width, double height);

// The bytes of a vector file painted by `paint` on a surface `make` creates (SVG or PDF).
std::string vectorPlotBytes(const std::string& path, StreamSurfaceMaker make, int width, int height,
                            const std::function<void(cairo_t*)>& paint) {
  std::string bytes;
  CairoSurface surface(make(appendToString, &bytes, width, height));
  // A PDF carries the time it was made: a fixed one keeps equal studies equal byte for byte.
  if (cairo_surface_get_type(surface.get()) == CAIRO_SURFACE_TYPE_PDF) {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                   "1970-01-01T00:00:00Z");
  }
  {
    CairoContext cr(cairo_create(surface.get()));
    paint(cr.get());
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(path + ": cannot draw the plot: " +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return bytes;
}

}  // namespace

PlotFiles writePlotFiles(const std::string& stem, int width, int height,
                         const std::function<void(cairo_t*)>& paint) {
  PlotFiles files;
  const auto write = [&files](const std::string& path, const std::function<void()>& save) {
    try {
      save();
      files.written.push_back(path);
    } catch (const io::IoError& e) {
      files.failures.emplace_back(e.what());
    }
  };
  const std::string png = stem + ".png", svg = stem + ".svg", pdf = stem + ".pdf";
  const RgbImage image = paintImage(width, height, paint);
  write(png, [&] { image.writePng(png); });
  const std::string svg_bytes =
      vectorPlotBytes(svg, cairo_svg_surface_create_for_stream, width, height, paint);
  write(svg, [&] { io::writeFileAtomically(svg, svg_bytes); });
  const std::string pdf_bytes =
      vectorPlotBytes(pdf, cairo_pdf_surface_create_for_stream, width, height, paint);
  write(pdf, [&] { io::writeFileAtomically(pdf, pdf_bytes); });
  return files;
}

}  // namespace corridor::sim::render
