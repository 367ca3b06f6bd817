#pragma once

// The typeface every picture's words are set in, for the render files that draw with Cairo.
// Private to sim/render: no Cairo type reaches a public header.

#include <cairo.h>

#include <string>
#include <string_view>

namespace corridor::sim::render {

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
