// A 5x7 bitmap font for ASCII 32..126 (lower case drawn as upper case): the
// overlay's and the path picture's text, with no font package.
#pragma once

#include <string>

#include "tools/render/image.h"

namespace fleet::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // glyph plus one column of spacing

// Width and height in pixels of `text` drawn at `scale` (one line).
int text_width(const std::string& text, int scale);
inline int text_height(int scale) { return kGlyphHeight * scale; }

// Draws `text` with its top-left corner at (x, y); characters outside the font draw as '?'.
void draw_text(Image& image, int x, int y, const std::string& text, const Rgb& color,
               int scale = 1);

}  // namespace fleet::render
