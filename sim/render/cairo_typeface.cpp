#include "sim/render/cairo_typeface.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <stdexcept>

namespace corridor::sim::render {

namespace {

constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

cairo_font_face_t* loadDejaVuSans() {
  // FreeType's library and face live as long as the process: Cairo keeps faces in its caches.
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  if (FT_Init_FreeType(&library) != 0 || FT_New_Face(library, kFontFile, 0, &face) != 0) {
    throw std::runtime_error(std::string("cannot load the font ") + kFontFile +
                             " (Debian package fonts-dejavu-core)");
  }
  return cairo_ft_font_face_create_for_ft_face(face, 0);
}

// The length of the well-formed UTF-8 sequence at text[i], 0 if there is none.
std::size_t sequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const std::size_t n = lead < 0x80           ? 1
                        : (lead >> 5) == 0x6  ? 2
                        : (lead >> 4) == 0xE  ? 3
                        : (lead >> 3) == 0x1E ? 4
                                              : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) >> 6) != 0x2) return 0;
  }
  return n;
}

}  // namespace

cairo_font_face_t* dejaVuSans() {
  static cairo_font_face_t* const face = loadDejaVuSans();
  return face;
}

void useTypeface(cairo_t* cr, double em_px) {
  cairo_set_font_face(cr, dejaVuSans());
  cairo_set_font_size(cr, em_px);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_SLIGHT);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

std::string validUtf8(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    out += n == 0 ? std::string_view("?") : text.substr(i, n);
    i += n == 0 ? 1 : n;
  }
  return out;
}

}  // namespace corridor::sim::render
