// The built-in fallback font: 6×10 pixel cells for printable ASCII (U+0020..U+007E), used when
// no TrueType file is found. Glyph data drawn for this project.
//
// Cell layout: row 0 is blank, rows 1..7 hold capitals and digits (baseline under row 7),
// rows 8..9 hold descenders; column 5 is blank spacing, so each glyph is 5 pixels wide.
#pragma once

#include <cstdint>

namespace ui {

constexpr int kBitmapFontCellWidth = 6;
constexpr int kBitmapFontCellHeight = 10;
constexpr int kBitmapFontBaseline = 8;  // pixel rows above the baseline
constexpr int kBitmapFontFirst = 32;
constexpr int kBitmapFontCount = 95;

// kBitmapFontRows[c - kBitmapFontFirst][r] is row r + 1 of character c: bit 4 is the leftmost
// column, bit 0 the fifth. Row 0 of every cell is blank and not stored.
extern const std::uint8_t kBitmapFontRows[kBitmapFontCount][kBitmapFontCellHeight - 1];

}  // namespace ui
