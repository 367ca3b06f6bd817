#pragma once

// The typeface every picture's words are set in, and Cairo's handles, for the render files that
// draw with Cairo.
// Private to sim/render: no Cairo type reaches a public header.

#include <cairo.h>

#include <memory>
#include <string>
#include <string_view>

namespace corridor::sim::render {

/// Frees Cairo's handles when they go out of scope.
struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
/// A drawing context that is destroyed with its owner.
using CairoContext = std::unique_ptr<cairo_t, CairoDeleter>;
/// A surface that is destroyed with its owner.
using CairoSurface = std::unique_ptr<cairo_surface_t, CairoDeleter>;

/// DejaVu Sans (Debian's fonts-dejavu-core) loaded through FreeType once per process, as a Cairo
/// font face: the same glyphs on every machine that has the package, whatever fontconfig would
/// pick. Throws std::runtime_error naming the font file when it cannot be loaded.
cairo_font_face_t* dejaVuSans();

/// Sets `cr` to draw DejaVu Sans at `em_px` pixels per em, grey anti-aliased.
void useTypeface(cairo_t* cr, double em_px);

/// `text` as valid UTF-8 (Cairo draws nothing of a string that is not): each byte that does not
/// start a well-formed sequence becomes '?'.
std::string validUtf8(std::string_view text);

}  // namespace corridor::sim::render
