#include "sim/render/text.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/cairo_typeface.h"

namespace corridor::sim::render {

namespace {

// A context on a 1 x 1 surface, for measuring text: one per thread (Cairo contexts are not
// shared across threads).
cairo_t* measuringContext() {
  thread_local CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  thread_local CairoContext context(cairo_create(surface.get()));
  return context.get();
}

std::vector<std::string> linesOf(std::string_view text) {
  std::vector<std::string> lines(1);
  for (const char c : text) {
    if (c == '\n')
      lines.emplace_back();
    else
      lines.back() += c;
  }
  for (auto& line : lines) line = validUtf8(line);
  return lines;
}

double advance(const std::string& line, int scale) {
  cairo_t* cr = measuringContext();
  useTypeface(cr, kEmPx * scale);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, line.c_str(), &extents);
  return extents.x_advance;
}

// One line: its glyphs' coverage rendered into an A8 mask, then blended in `colour`.
void drawLine(RgbImage& image, int x, int y, const std::string& line, Rgb colour, int scale) {
  if (line.empty()) return;
  const int margin = 2 * scale;  // accents above the capitals, descenders, side bearings
  const int w = static_cast<int>(std::ceil(advance(line, scale))) + 2 * margin;
  const int h = kLineAdvance * scale + 2 * margin;
  CairoSurface mask(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
  CairoContext cr(cairo_create(mask.get()));
  useTypeface(cr.get(), kEmPx * scale);
  cairo_move_to(cr.get(), margin, margin + 7.0 * scale);
  cairo_show_text(cr.get(), line.c_str());
  cairo_surface_flush(mask.get());
  const unsigned char* coverage = cairo_image_surface_get_data(mask.get());
  const int stride = cairo_image_surface_get_stride(mask.get());
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const unsigned char a = coverage[j * stride + i];
      if (a != 0) image.blendPixel(x - margin + i, y - margin + j, colour, a / 255.0);
    }
  }
}

}  // namespace

void drawText(RgbImage& image, int x, int y, std::string_view text, Rgb colour, int scale) {
  const int s = std::max(scale, 1);
  const std::vector<std::string> lines = linesOf(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    drawLine(image, x, y + static_cast<int>(k) * kLineAdvance * s, lines[k], colour, s);
  }
}

void drawLabel(RgbImage& image, int x, int y, std::string_view text, Rgb colour, Rgb background,
               int scale, int pad) {
  const int p = std::max(pad, 0);
  image.fillRect(x - p, y - p, textWidth(text, scale) + 2 * p, textHeight(text, scale) + 2 * p,
                 background);
  drawText(image, x, y, text, colour, scale);
}

int textWidth(std::string_view text, int scale) {
  const int s = std::max(scale, 1);
  double widest = 0.0;
  for (const auto& line : linesOf(text)) widest = std::max(widest, advance(line, s));
  return static_cast<int>(std::ceil(widest));
}

int textHeight(std::string_view text, int scale) {
  if (text.empty()) return 0;
  const int s = std::max(scale, 1);
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  return ((lines - 1) * kLineAdvance + kGlyphHeight) * s;
}

}  // namespace corridor::sim::render
