// The UI font: glyph metrics plus one 8-bit alpha atlas that the backend uploads as a texture.
//
// build() bakes ASCII (U+0020..U+007E), Latin-1 (U+00A0..U+00FF) and U+FFFD from a TrueType
// file through stb_truetype, at config.pixel_size × content_scale framebuffer pixels, with no
// oversampling so glyphs land on whole pixels (crisp, no resampling). When the file cannot be
// read or parsed it falls back to the built-in 6×10 bitmap font (bitmap_font.h), magnified by a
// whole factor close to the requested size. Either way the font is usable after build().
//
// The atlas also holds a 3×3 block of opaque texels; white_uv() is the centre of it, so every
// untextured primitive of a draw list samples alpha 1 and all of them share the font texture.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ui/types.h"

namespace ui {

// One glyph's quad. x is relative to the pen, y to the top of the text line (so y grows down
// from the line top; the baseline is at ascent()). u, v are normalised atlas coordinates.
struct Glyph {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  float advance = 0;  // pen advance in pixels (not rounded)
  bool visible() const { return x1 > x0 && y1 > y0; }
};

struct FontConfig {
  std::string path;           // a .ttf file; empty: find_system_font()
  float pixel_size = 15.0f;   // line size in logical pixels, multiplied by the content scale
};

// The first readable DejaVu Sans of the usual system locations, or "" when there is none.
// The environment variable SILCLIP_UI_FONT, when set to a readable file, comes first.
std::string find_system_font();

class Font {
 public:
  Font();

  // (Re)builds glyphs and atlas. Returns true when the TrueType file was used, false when the
  // bitmap fallback was. Increments version() so a backend knows to upload the atlas again.
  bool build(const FontConfig& config, float content_scale);

  bool is_bitmap() const { return bitmap_; }
  const std::string& source_path() const { return source_path_; }  // "" for the bitmap font
  float pixel_size() const { return pixel_size_; }    // framebuffer pixels
  float line_height() const { return line_height_; }  // distance between baselines
  float ascent() const { return ascent_; }            // line top to baseline

  // The glyph of `codepoint`; U+FFFD's (or '?') when the font lacks it.
  const Glyph& glyph(std::uint32_t codepoint) const;
  // The pen adjustment between `left` and `right` (pixels, usually negative: "AV", "To"), from
  // the font's kerning ('kern' or GPOS pair adjustments, through stb_truetype), for the baked
  // code points; 0 for the bitmap font and for pairs the font does not kern.
  float kerning(std::uint32_t left, std::uint32_t right) const;
  bool has_glyph(std::uint32_t codepoint) const;

  // Width of the widest line of UTF-8 `text` ('\n' breaks lines), and its size including the
  // height of all lines.
  float text_width(std::string_view text) const;
  Vec2 text_size(std::string_view text) const;

  int atlas_width() const { return atlas_width_; }
  int atlas_height() const { return atlas_height_; }
  const std::vector<std::uint8_t>& atlas_alpha() const { return atlas_; }  // row-major, top row first
  Vec2 white_uv() const { return white_uv_; }
  std::uint32_t version() const { return version_; }

 private:
  bool build_truetype(const std::string& path, float size_px);
  void build_bitmap(float size_px);
  void add_glyph(std::uint32_t codepoint, const Glyph& g);
  void finish_lookup();

  bool bitmap_ = true;
  std::string source_path_;
  float pixel_size_ = 0, line_height_ = 0, ascent_ = 0;
  int atlas_width_ = 0, atlas_height_ = 0;
  std::vector<std::uint8_t> atlas_;
  Vec2 white_uv_;
  std::uint32_t version_ = 0;

  // Glyphs in a flat array; code points below 256 index it through latin1_ (-1: absent),
  // the others through wide_, sorted by code point.
  std::vector<Glyph> glyphs_;
  int latin1_[256];
  std::vector<std::pair<std::uint32_t, int>> wide_;
  int fallback_ = -1;  // index of U+FFFD, else of '?'
  // Kerned pairs, key left << 16 | right (both below U+10000), sorted: a few hundred entries;
  // the pairs of left code point c < 256 are kern_[kern_start_[c] .. kern_start_[c + 1]).
  std::vector<std::pair<std::uint32_t, float>> kern_;
  std::uint32_t kern_start_[257] = {};
};

}  // namespace ui
